"""Queue a study's declared variants as DVC experiments (issue 20, docs/rl.md "Study 2").

Each declared variant of a study's ``study.yaml`` becomes
``dvc exp run --queue -n <variant> -S <study>/params.yaml:<key>=<value> ... <study>/dvc.yaml``;
DVC's queue runs them (one worker, ``make study``) and its run-cache restores the
stages a variant leaves unchanged. Run from the repository's root, with the study files
committed (an experiment starts from the workspace). Each study's ``queue_variants.py``
calls :func:`main` with its directory.
"""

from __future__ import annotations

import copy
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import yaml

OPTIONS = ("--dry-run", "--stage-b")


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


def set_args(params: Path, settings: dict[str, Any]) -> list[str]:
    """``-S`` options for DVC (values as JSON, which DVC reads as YAML)."""
    args = []
    for key, value in settings.items():
        args += ["-S", f"{params}:{key}={json.dumps(value)}"]
    return args


def experiment_name(variant: str, stage_b: bool) -> str:
    """The DVC experiment of a declared variant: ``<variant>-b`` for its stage B."""
    return f"{variant}-b" if stage_b else variant


def variant_settings(declaration: dict, names: list[str], stage_b: bool) -> dict[str, dict]:
    """The keys each named variant sets (every declared variant where ``names`` is empty,
    unless the declaration sets ``only_named``), stage B's keys under them with
    ``stage_b``; ValueError naming an unknown variant or the missing names."""
    variants = declaration["variants"]
    unknown = [n for n in names if n not in variants]
    if unknown:
        known = ", ".join(variants)
        raise ValueError(f"unknown variant(s) {', '.join(unknown)} (study.yaml: {known})")
    if not names and declaration.get("only_named"):  # a study that runs chosen variants only
        raise ValueError(f"name the variants to run: {declaration['only_named']}")
    extra = flatten(declaration["stage_b"]) if stage_b else {}
    return {name: {**extra, **variants[name].get("set", {})} for name in names or list(variants)}


def with_settings(params: dict[str, Any], settings: dict[str, Any]) -> dict[str, Any]:
    """``params`` with the dotted ``settings`` set, as ``dvc exp run -S`` sets them (a
    missing section is created); the input is not changed."""
    out = copy.deepcopy(params)
    for key, value in settings.items():
        *sections, last = key.split(".")
        node = out
        for section in sections:
            node = node.setdefault(section, {})
        node[last] = value
    return out


def queue_commands(
    declaration: dict, names: list[str], stage_b: bool, study: Path
) -> list[list[str]]:
    """One ``dvc exp run --queue`` per variant of the study in ``study`` (relative to the
    repository's root); ValueError naming an unknown variant."""
    commands = []
    for name, settings in variant_settings(declaration, names, stage_b).items():
        args = set_args(study / "params.yaml", settings)
        exp_name = experiment_name(name, stage_b)
        commands.append(
            ["dvc", "exp", "run", "--queue", "-n", exp_name, *args, str(study / "dvc.yaml")]
        )
    return commands


def main(study_dir: Path, argv: list[str]) -> int:
    """``studies/<study>/queue_variants.py [--dry-run] [--stage-b] [VARIANT ...]`` for the
    study in ``study_dir`` (two levels below the repository's root); exit 2 on bad input."""
    root = study_dir.parents[1]
    dry = "--dry-run" in argv
    stage_b = "--stage-b" in argv
    names = [a for a in argv if not a.startswith("--")]
    bad = [a for a in argv if a.startswith("--") and a not in OPTIONS]
    if bad:
        print(f"error: unknown option {bad[0]} ({', '.join(OPTIONS)})", file=sys.stderr)
        return 2
    declaration_path = study_dir / "study.yaml"
    try:
        declaration = yaml.safe_load(declaration_path.read_text(encoding="utf-8"))
        commands = queue_commands(declaration, names, stage_b, study_dir.relative_to(root))
    except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError) as err:
        print(f"error: {declaration_path}: {err}", file=sys.stderr)
        return 2
    for cmd in commands:
        print(" ".join(cmd))
        if not dry:
            subprocess.run(cmd, cwd=root, check=True)
    return 0
