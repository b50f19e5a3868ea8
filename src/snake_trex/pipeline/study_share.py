"""Share a study's experiments between machines with DVC's own commands (issue 26).

DVC keeps an experiment as a git ref in the clone that ran it. ``dvc exp push <git
remote> <name>...`` sends the refs through git and the experiment's cached outputs (and,
with ``--run-cache``, its run history) to the DVC remote; ``dvc exp pull`` brings them
into another clone, where ``dvc exp show`` and ``repro study-table`` read them as that
clone's own. This module checks the names against the study's declaration and turns
DVC's failures into one line naming the remote or the variant (docs/pipeline.md,
"One study on several machines").
"""

from __future__ import annotations

import subprocess
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path


class ShareError(ValueError):
    """A variant, remote or DVC call that cannot be shared; its message is one line."""


@dataclass(frozen=True)
class Share:
    """What one push or pull moves: the study's experiments found, and those not."""

    moved: tuple[str, ...]
    absent: tuple[str, ...]


def experiment_names(variants: Iterable[str], stage_b: bool) -> list[str]:
    """The DVC experiment names of declared ``variants``, as the queue names them."""
    from snake_trex.pipeline.study_queue import experiment_name

    return [experiment_name(v, stage_b) for v in variants]


def choose(declared: Sequence[str], requested: Sequence[str]) -> list[str]:
    """``requested`` (every declared variant if empty); ShareError naming an undeclared one."""
    unknown = [n for n in requested if n not in declared]
    if unknown:
        raise ShareError(
            f"unknown variant(s) {', '.join(unknown)} (study.yaml: {', '.join(declared)})"
        )
    return list(requested) or list(declared)


def _dvc(args: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    try:
        return subprocess.run(["dvc", *args], cwd=cwd, capture_output=True, text=True)
    except OSError as err:
        raise ShareError(f"cannot run dvc ({err})") from None


def _last_error(result: subprocess.CompletedProcess[str]) -> str:
    """DVC's own error line (``ERROR: ...``), or its last line of output."""
    lines = [ln.strip() for ln in (result.stderr + result.stdout).splitlines() if ln.strip()]
    errors = [ln for ln in lines if ln.startswith("ERROR")]
    text = (errors or lines or [f"exit code {result.returncode}"])[-1]
    return text.removeprefix("ERROR:").strip()


def listed(git_remote: str | None, rev: str, cwd: Path) -> set[str]:
    """The experiment names ``dvc exp list`` reports for baseline ``rev``, in this clone
    (``git_remote`` None) or on a git remote; ShareError if the remote cannot be read."""
    args = ["exp", "list", *([git_remote] if git_remote else []), "--rev", rev, "--name-only"]
    result = _dvc(args, cwd)
    if result.returncode != 0:
        where = f"git remote {git_remote!r}" if git_remote else "this clone"
        raise ShareError(f"{where}: cannot list experiments ({_last_error(result)})")
    return {ln.strip() for ln in result.stdout.splitlines() if ln.strip()}


def share(
    direction: str,
    git_remote: str,
    names: Sequence[str],
    rev: str,
    cwd: Path,
    dvc_remote: str | None = None,
    strict: bool = False,
) -> Share:
    """Push or pull the experiments ``names`` of baseline ``rev`` with their cached outputs
    and run-cache. Names the source does not have are returned as ``absent`` (a variant
    not run yet), or refused with ShareError when ``strict`` (the user named them)."""
    if direction not in ("push", "pull"):
        raise ShareError(f"direction must be push or pull, not {direction!r}")
    source = listed(None if direction == "push" else git_remote, rev, cwd)
    present = [n for n in names if n in source]
    absent = tuple(n for n in names if n not in source)
    where = "this clone" if direction == "push" else f"git remote {git_remote!r}"
    if strict and absent:
        raise ShareError(f"{where} has no experiment {', '.join(absent)} of baseline {rev}")
    if not present:
        raise ShareError(f"{where} has none of the study's experiments of baseline {rev}")
    args = ["exp", direction, git_remote, *present, "--rev", rev, "--run-cache"]
    if dvc_remote:
        args += ["--remote", dvc_remote]
    result = _dvc(args, cwd)
    if result.returncode != 0:
        raise ShareError(f"dvc exp {direction} {git_remote}: {_last_error(result)}")
    return Share(tuple(present), absent)
