"""Files a generator script writes (calibration/generate.py, studies/paper_scale/generate.py):
write the stale ones, or with ``check`` only name them (the tests run the check)."""

from __future__ import annotations

from pathlib import Path

import yaml


def stages_yaml(header: str, stages: dict) -> str:
    """A dvc.yaml's text: ``header`` (comments) and the stages, in their order."""
    return header + yaml.safe_dump(
        {"stages": stages}, sort_keys=False, width=100, allow_unicode=True
    )


def write_or_check(files: dict[Path, str], root: Path, generator: str, check: bool) -> int:
    """Write every file of ``files`` whose text differs; with ``check`` write nothing and
    return 1 if any differs. Paths are printed relative to ``root``."""
    stale = [p for p, text in files.items() if not p.is_file() or p.read_text() != text]
    if check:
        for path in stale:
            print(f"{path.relative_to(root)}: differs from what {generator} writes")
        return 1 if stale else 0
    for path in stale:
        path.write_text(files[path])
        print(f"wrote {path.relative_to(root)}")
    return 0
