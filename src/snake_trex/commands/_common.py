"""Helpers shared by the ``repro`` stage commands: parameters, logging, atomic JSON."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import typer

PARAMS_OPTION = typer.Option(Path("params.yaml"), "--params", help="Validated parameter file.")
DEMOS_OPTION = typer.Option(Path("data/demonstrations.npz"), help="Trajectory file.")


def setup_logging(verbose: bool = False) -> None:
    from rich.logging import RichHandler

    logging.basicConfig(
        level=logging.DEBUG if verbose else logging.INFO,
        format="%(message)s",
        handlers=[RichHandler(show_path=False, rich_tracebacks=False)],
        force=True,
    )


def load_params_or_exit(path: Path):  # type: ignore[no-untyped-def]
    """Validated parameters, or a one-line error and exit code 2."""
    from snake_trex.config import ConfigError, load_params

    try:
        return load_params(path)
    except ConfigError as err:
        typer.echo(f"error: {err}", err=True)
        raise typer.Exit(2) from None


def check_approach(params, approach: str) -> None:  # type: ignore[no-untyped-def]
    """Exit 2 unless ``approach`` is one of ``reward_net.approaches``."""
    if approach not in params.reward_net.approaches:
        known = ", ".join(params.reward_net.approaches)
        raise fail(f"--approach: {approach!r} is not in reward_net.approaches ({known})")


def fail(message: str) -> typer.Exit:
    """Print ``message`` as an error and return the exit to raise (code 2: bad input)."""
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(2)


def load_split_or_exit(  # type: ignore[no-untyped-def]
    path: Path, n_train: int, n_test: int, task: str | None = None, inputs: str = "observation"
):
    """The train / test demonstrations of ``path`` (section 4.1), or exit 2 naming the file
    (also when they were rolled out on another ``task`` than the parameters', or lack the
    steps' arrays the reward nets' ``inputs`` need: ``reward_net.inputs``)."""
    from snake_trex.preference.trajectories import (
        TrajectoryFileError,
        load_trajectories,
        split_train_test,
    )

    try:
        trajectories = load_trajectories(path, task, inputs)
        return split_train_test(trajectories, n_train, n_test)
    except (TrajectoryFileError, ValueError) as err:
        raise fail(f"{path}: {err}" if str(path) not in str(err) else str(err)) from None


def read_json(path: Path) -> Any:
    """Parsed JSON of ``path``, or exit 2 naming the file and the problem."""
    try:
        return json.loads(path.read_text())
    except FileNotFoundError:
        raise fail(f"{path}: file is missing") from None
    except (OSError, json.JSONDecodeError) as err:
        raise fail(f"{path}: not readable JSON ({err})") from None


def write_json(path: Path, payload: Any) -> None:
    """Write ``payload`` as indented JSON, atomically (temp file + rename)."""
    from snake_trex.io import atomic_write_text

    atomic_write_text(path, json.dumps(payload, indent=2, sort_keys=True) + "\n")


def write_metrics(
    path: Path, payload: dict[str, Any], params: Path, stage: str, start: float
) -> None:
    """``write_json`` with the stage's provenance record under ``"provenance"``.

    ``start`` is the stage's ``time.perf_counter()`` at its beginning (for the wall time).
    """
    import time

    from snake_trex.pipeline.provenance import collect_provenance

    record = collect_provenance(params, stage, time.perf_counter() - start)
    write_json(path, {**payload, "provenance": record})
