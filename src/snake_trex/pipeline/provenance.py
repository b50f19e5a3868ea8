"""Provenance of a pipeline output: commit, parameter hash, versions, machine, wall time.

Every regenerated table, metrics file and figure gets a sidecar JSON (see
:func:`sidecar_path`) or the table directory one ``provenance.json``; ``repro
compare-tables`` prints it at the top of its report. Cheap by design: no heavy imports
(torch's thread count is read only if torch is already imported by the calling stage).

``kernels`` records what decides which arithmetic kernels ran, and so whether another
machine can give the same bytes (issue 29; docs/pipeline.md, "Same bytes on another
machine"): the CPU's vendor and instruction-set flags, torch's CPU capability and BLAS
(if torch is loaded), numpy's BLAS and the core type it chose (if numpy is loaded), and
the environment variables that hold those libraries below what the CPU offers.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import os
import platform
import re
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

#: CPU flags (``/proc/cpuinfo``) the libraries' kernel dispatch reads: ATen's CPU
#: capability (AVX2 / AVX-512), MKL's code path, oneDNN's bfloat16 products
#: (AVX512-BF16, AMX) under ``matmul_precision: medium``, OpenBLAS's core type.
KERNEL_CPU_FLAGS: tuple[str, ...] = (
    "sse4_2",
    "avx",
    "avx2",
    "fma",
    "f16c",
    "avx_vnni",
    "avx512f",
    "avx512dq",
    "avx512bw",
    "avx512vl",
    "avx512_vnni",
    "avx512_bf16",
    "avx512_fp16",
    "amx_tile",
    "amx_bf16",
    "amx_int8",
)
#: Environment variables that hold a library's kernels below what the CPU offers (read
#: when the library loads, MKL's at its first call): oneDNN (and its old name), ATen, MKL,
#: OpenBLAS, numpy's own loops; and the switch that turns the package's pins off
#: (:mod:`snake_trex._kernels`).
KERNEL_ENV_VARS: tuple[str, ...] = (
    "ONEDNN_MAX_CPU_ISA",
    "DNNL_MAX_CPU_ISA",
    "ATEN_CPU_CAPABILITY",
    "MKL_CBWR",
    "MKL_ENABLE_INSTRUCTIONS",
    "OPENBLAS_CORETYPE",
    "NPY_DISABLE_CPU_FEATURES",
    "SNAKE_TREX_NATIVE_KERNELS",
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
    return _cpuinfo_field("model name") or platform.processor() or "unknown"


def _cpuinfo_field(name: str) -> str | None:
    """The first processor's ``name`` field of ``/proc/cpuinfo``, None if unreadable."""
    from snake_trex._kernels import cpuinfo_field

    try:
        return cpuinfo_field(Path("/proc/cpuinfo").read_text(encoding="utf-8"), name)
    except OSError:
        return None


def cpu_flags(names: tuple[str, ...] = KERNEL_CPU_FLAGS) -> dict[str, bool] | str:
    """Whether the CPU has each flag of ``names`` (``/proc/cpuinfo``), else ``'unknown'``."""
    flags = _cpuinfo_field("flags")
    if flags is None:
        return "unknown"
    present = set(flags.split())
    return {name: name in present for name in names}


def torch_kernels() -> dict[str, str] | str:
    """torch's CPU capability and BLAS if torch is already imported, else ``'torch not loaded'``.

    ``cpu_capability``: the vector width of ATen's own kernels (``DEFAULT``, ``AVX2``,
    ``AVX512``); ``blas``, ``mkl``, ``onednn``: what ``torch.__config__.show()`` says it
    was built with (``'none'`` where it names none).
    """
    torch = sys.modules.get("torch")
    if torch is None:
        return "torch not loaded"
    try:
        config = torch.__config__.show()
        capability = str(torch.backends.cpu.get_cpu_capability())
    except Exception:  # pragma: no cover - defensive, torch half-initialised
        return "unknown"

    def found(pattern: str) -> str:
        match = re.search(pattern, config)
        return match.group(1).strip() if match else "none"

    return {
        "cpu_capability": capability,
        "blas": found(r"BLAS_INFO=([^,\s]+)"),
        "mkl": found(r"Math Kernel Library Version ([^\n]+)"),
        "onednn": found(r"(?:MKL-DNN|oneDNN) (v[^\s]+)"),
    }


def numpy_blas() -> list[dict[str, str]] | str:
    """The BLAS libraries loaded in this process and the core type each chose
    (``threadpoolctl``), if numpy is already imported, else ``'numpy not loaded'``.

    numpy's OpenBLAS picks its kernels (``architecture``, e.g. ``Haswell``, ``SkylakeX``)
    by the CPU when it loads; torch's MKL is linked into torch and not listed here.
    """
    if "numpy" not in sys.modules:
        return "numpy not loaded"
    try:
        import threadpoolctl

        info = threadpoolctl.threadpool_info()
    except Exception:  # pragma: no cover - defensive, threadpoolctl missing or failing
        return "unknown"
    return [
        {key: str(lib.get(key, "unknown")) for key in ("internal_api", "version", "architecture")}
        for lib in info
        if lib.get("user_api") == "blas"
    ]


def numpy_simd() -> list[str] | str:
    """The SIMD targets numpy's own loops may dispatch to in this process (those of its
    build that this CPU has and ``NPY_DISABLE_CPU_FEATURES`` left on), if numpy is loaded."""
    if "numpy" not in sys.modules:
        return "numpy not loaded"
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:  # pragma: no cover - another numpy layout
        return "unknown"
    return [name for name in __cpu_dispatch__ if __cpu_features__.get(name)]


def kernel_record() -> dict[str, Any]:
    """What decides the arithmetic kernels of this process (module docstring, issue 29)."""
    return {
        "cpu_vendor": _cpuinfo_field("vendor_id") or "unknown",
        "cpu_flags": cpu_flags(),
        "torch": torch_kernels(),
        "numpy_blas": numpy_blas(),
        "numpy_simd": numpy_simd(),
        "env": {name: os.environ.get(name, "unset") for name in KERNEL_ENV_VARS},
    }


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
        "kernels": kernel_record(),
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
