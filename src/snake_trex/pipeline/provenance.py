"""Provenance of a pipeline output: commit, parameter hash, versions, machine, wall time.

Every regenerated table, metrics file and figure gets a sidecar JSON (see
:func:`sidecar_path`) or the table directory one ``provenance.json``; ``repro
compare-tables`` prints it at the top of its report. Cheap by design: no heavy imports
(torch's thread count is read only if torch is already imported by the calling stage).
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import os
import platform
import subprocess
import sys
from collections.abc import Mapping
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

#: Distributions whose versions are recorded (PyPI names).
TRACKED_PACKAGES: tuple[str, ...] = (
    "mujoco",
    "gymnasium",
    "stable-baselines3",
    "torch",
    "dvc",
)
#: Keys every provenance record has (checked when ``compare-tables`` reads one).
REQUIRED_KEYS: tuple[str, ...] = (
    "stage",
    "git_commit",
    "params_sha256",
    "versions",
    "cpu_model",
    "cpu_count",
    "wall_time_s",
)


#: What the pipeline itself writes, relative to the repository's top: ``dvc.lock`` and the
#: directories every ``dvc.yaml`` output lies under (tests/test_dvc_deps.py checks it).
#: A stage that runs while earlier stages' committed outputs are rewritten is still the
#: code of HEAD, so changes here do not make the commit ``-dirty``.
PIPELINE_OUTPUTS: tuple[str, ...] = (
    "dvc.lock",
    "data",
    "models",
    "repro",
    # the calibration pipeline's (calibration/dvc.yaml, docs/calibration.md)
    "calibration/dvc.lock",
    "calibration/data",
    "calibration/models",
    "calibration/results",
    # the calibration's switch study (studies/calibration_switches/, docs/calibration.md)
    "studies/calibration_switches/dvc.lock",
    "studies/calibration_switches/models",
    "studies/calibration_switches/results",
    # the cross-task pipeline (cross_task/dvc.yaml, docs/calibration.md)
    "cross_task/dvc.lock",
    "cross_task/results",
)


def git_commit(cwd: Path | str | None = None) -> str:
    """``git rev-parse HEAD``, plus ``-dirty`` if tracked files changed; else ``'unknown'``.

    Changes to the pipeline's own outputs (:data:`PIPELINE_OUTPUTS`) do not count.
    """
    try:
        head = subprocess.run(
            ["git", "rev-parse", "HEAD"],
            cwd=cwd,
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    if not head:
        return "unknown"
    outside_outputs = [":/", *(f":(top,exclude){path}" for path in PIPELINE_OUTPUTS)]
    try:
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", *outside_outputs],
            cwd=cwd,
            capture_output=True,
            text=True,
            timeout=10,
            check=True,
        ).stdout
    except (OSError, subprocess.SubprocessError):
        return head
    return f"{head}-dirty" if status.strip() else head


def file_sha256(path: Path | str) -> str:
    """sha256 of the file's bytes, ``'missing'`` if it does not exist."""
    p = Path(path)
    if not p.is_file():
        return "missing"
    return hashlib.sha256(p.read_bytes()).hexdigest()


def package_versions(names: tuple[str, ...] = TRACKED_PACKAGES) -> dict[str, str]:
    """Python version plus installed versions of ``names`` (``'not installed'`` if absent)."""
    versions = {"python": platform.python_version()}
    for name in names:
        try:
            versions[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def cpu_model() -> str:
    """CPU model name from ``/proc/cpuinfo`` (Linux), else :func:`platform.processor`."""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def torch_threads() -> int | str:
    """``torch.get_num_threads()`` if torch is already imported, else ``'torch not loaded'``."""
    torch = sys.modules.get("torch")
    if torch is None:
        return "torch not loaded"
    try:
        return int(torch.get_num_threads())
    except Exception:  # pragma: no cover - defensive, torch half-initialised
        return "unknown"


def collect_provenance(params_path: Path | str, stage: str, wall_time_s: float) -> dict[str, Any]:
    """Provenance record of one stage run (JSON-serialisable)."""
    params = Path(params_path)
    return {
        "stage": stage,
        "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
        "git_commit": git_commit(params.parent if params.parent.is_dir() else None),
        "params_file": str(params),
        "params_sha256": file_sha256(params),
        "versions": package_versions(),
        "cpu_model": cpu_model(),
        "cpu_count": os.cpu_count(),
        "torch_threads": torch_threads(),
        "omp_num_threads": os.environ.get("OMP_NUM_THREADS", "unset"),
        "wall_time_s": round(float(wall_time_s), 3),
    }


def sidecar_path(output: Path | str) -> Path:
    """Sidecar of an output file: ``metrics.json`` -> ``metrics.json.provenance.json``."""
    p = Path(output)
    return p.with_name(p.name + ".provenance.json")


def write_provenance(path: Path | str, info: Mapping[str, Any]) -> None:
    """Write ``info`` as indented JSON to ``path`` atomically (temp file + ``os.replace``)."""
    from snake_trex.io import atomic_write_text

    atomic_write_text(path, json.dumps(dict(info), indent=2, sort_keys=True) + "\n")


def read_provenance(path: Path | str) -> dict[str, Any]:
    """Read a provenance JSON; ``ValueError`` naming the file if malformed/incomplete."""
    p = Path(path)
    try:
        data = json.loads(p.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as exc:
        raise ValueError(f"{p}: not readable provenance JSON ({exc})") from None
    if not isinstance(data, dict):
        raise ValueError(f"{p}: provenance must be a JSON object")
    missing = [k for k in REQUIRED_KEYS if k not in data]
    if missing:
        raise ValueError(f"{p}: provenance lacks key(s) {missing}")
    return data
