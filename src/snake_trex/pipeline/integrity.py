"""Do the committed results match what ``dvc.lock`` says produced them? (issue 6)

Every ``cache: false`` output under ``repro/`` (tables, metrics, figures, the comparison
report) is in git *and* recorded in ``dvc.lock`` with its MD5, as DVC 3 computes it: the
MD5 of a file's bytes, and for a directory the MD5 of the JSON list of its files'
``{"md5", "relpath"}`` entries, sorted by path, with a ``.dir`` suffix. A committed
result that was edited by hand, or left over from another run, no longer matches.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from snake_trex.io import read_yaml


def dir_entries(path: Path) -> list[dict[str, str]]:
    """A directory's ``{"md5", "relpath"}`` entries as in DVC 3's ``.dir`` manifest."""
    entries = [
        {"md5": hashlib.md5(p.read_bytes()).hexdigest(), "relpath": p.relative_to(path).as_posix()}
        for p in sorted(path.rglob("*"))
        if p.is_file()
    ]
    return sorted(entries, key=lambda e: e["relpath"])


def dvc_md5(path: Path) -> str:
    """DVC 3's MD5 of a file or a directory (``<md5>.dir``)."""
    if path.is_file():
        return hashlib.md5(path.read_bytes()).hexdigest()
    entries = dir_entries(path)
    return hashlib.md5(json.dumps(entries, sort_keys=True).encode()).hexdigest() + ".dir"


def locked_outputs(root: Path, prefix: str = "repro/") -> dict[str, str]:
    """Path -> MD5 of every output under ``prefix`` recorded in ``root/dvc.lock``."""
    lock_path = root / "dvc.lock"
    lock = read_yaml(lock_path)  # YamlError (a ValueError) names the file
    outputs: dict[str, str] = {}
    for name, stage in (lock or {}).get("stages", {}).items():
        for out in stage.get("outs", []):
            if out["path"].startswith(prefix):
                if "md5" not in out:
                    raise ValueError(f"{lock_path}: stage {name}: output {out['path']} has no md5")
                outputs[out["path"]] = out["md5"]
    return outputs


def check_results(root: Path, prefix: str = "repro/") -> list[str]:
    """Problems found: missing outputs and outputs whose MD5 differs from ``dvc.lock``."""
    problems = []
    for rel, expected in sorted(locked_outputs(root, prefix).items()):
        path = root / rel
        if not path.exists():
            problems.append(f"{rel}: missing (dvc.lock records {expected})")
        elif (actual := dvc_md5(path)) != expected:
            problems.append(f"{rel}: md5 {actual} differs from dvc.lock's {expected}")
    return problems
