"""Queue the study's variants as DVC experiments (issue 20, docs/rl.md "Study 2").

Each declared variant of study.yaml becomes
``dvc exp run --queue -n <variant> -S studies/paper_scale/params.yaml:<key>=<value> ...
studies/paper_scale/dvc.yaml``; DVC's queue runs them (``dvc queue start --jobs 2``) and
its run-cache restores the stages a variant leaves unchanged. Run from the repository's
root, with the study files committed (an experiment starts from the workspace).

    python studies/paper_scale/queue_variants.py [--dry-run] [--stage-b] [VARIANT ...]
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import yaml

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PARAMS = HERE.relative_to(ROOT) / "params.yaml"
PIPELINE = HERE.relative_to(ROOT) / "dvc.yaml"


def flatten(tree: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"policy": {"agents": [0]}}`` -> ``{"policy.agents": [0]}``."""
    out: dict[str, Any] = {}
    for key, value in tree.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flatten(value, name + "."))
        else:
            out[name] = value
    return out


def set_args(settings: dict[str, Any]) -> list[str]:
    """``-S`` options for DVC (values as JSON, which DVC reads as YAML)."""
    args = []
    for key, value in settings.items():
        args += ["-S", f"{PARAMS}:{key}={json.dumps(value)}"]
    return args


def queue_commands(declaration: dict, names: list[str], stage_b: bool) -> list[list[str]]:
    """One ``dvc exp run --queue`` per variant; ValueError naming an unknown variant."""
    variants = declaration["variants"]
    unknown = [n for n in names if n not in variants]
    if unknown:
        known = ", ".join(variants)
        raise ValueError(f"unknown variant(s) {', '.join(unknown)} (study.yaml: {known})")
    extra = flatten(declaration["stage_b"]) if stage_b else {}
    commands = []
    for name in names or list(variants):
        settings = {**extra, **variants[name].get("set", {})}
        exp_name = f"{name}-b" if stage_b else name
        commands.append(
            ["dvc", "exp", "run", "--queue", "-n", exp_name, *set_args(settings), str(PIPELINE)]
        )
    return commands


def main(argv: list[str]) -> int:
    dry = "--dry-run" in argv
    stage_b = "--stage-b" in argv
    names = [a for a in argv if not a.startswith("--")]
    bad = [a for a in argv if a.startswith("--") and a not in ("--dry-run", "--stage-b")]
    if bad:
        print(f"error: unknown option {bad[0]} (--dry-run, --stage-b)", file=sys.stderr)
        return 2
    try:
        declaration = yaml.safe_load((HERE / "study.yaml").read_text(encoding="utf-8"))
        commands = queue_commands(declaration, names, stage_b)
    except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError) as err:
        print(f"error: {HERE / 'study.yaml'}: {err}", file=sys.stderr)
        return 2
    for cmd in commands:
        print(" ".join(cmd))
        if not dry:
            subprocess.run(cmd, cwd=ROOT, check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
