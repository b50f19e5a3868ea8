"""Helpers shared by the ``repro`` stage commands: options, errors, logging, JSON files.

Every command module imports this at its top, and the CLI imports every command module,
so every stage depends on this file: it reaches no step's code. Helpers that do are
modules of their own, imported inside the commands that use them (``_params``,
``_demonstrations``, ``_metrics``; docs/pipeline.md, "What a stage depends on").
"""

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
    # PyOpenGL (offscreen MuJoCo rendering) logs at INFO that its optional accelerator
    # is missing: noise before a command's own lines, or before its one-line error
    logging.getLogger("OpenGL").setLevel(logging.WARNING)


def fail(message: str) -> typer.Exit:
    """Print ``message`` as an error and return the exit to raise (code 2: bad input)."""
    typer.echo(f"error: {message}", err=True)
    return typer.Exit(2)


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
