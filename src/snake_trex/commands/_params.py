"""The validated parameters of a stage command (:mod:`snake_trex.config`), or exit 2.

Imported inside the commands that read ``--params``, never at a command module's top:
the CLI imports every command module, so a top-level import would make every stage
depend on config.py and each step's validation model (docs/pipeline.md, "What a stage
depends on").
"""

from __future__ import annotations

from pathlib import Path

import typer

from snake_trex.commands._common import fail
from snake_trex.config import ConfigError, load_params


def load_params_or_exit(path: Path):  # type: ignore[no-untyped-def]
    """Validated parameters, or a one-line error and exit code 2."""
    try:
        return load_params(path)
    except ConfigError as err:
        typer.echo(f"error: {err}", err=True)
        raise typer.Exit(2) from None


def listwise_or_exit(params, path: Path, listwise: bool):  # type: ignore[no-untyped-def]
    """``params``, or with ``listwise`` its :meth:`~snake_trex.config.Params.listwise`
    version (the extension's loss and approaches in ``reward_net``); exit 2 naming
    ``extension_listwise`` if the file has no such section."""
    if not listwise:
        return params
    try:
        return params.listwise()
    except ValueError as err:
        raise fail(f"{path}: {err}") from None


def check_approach(params, approach: str, section: str = "reward_net") -> None:  # type: ignore[no-untyped-def]
    """Exit 2 unless ``approach`` is one of ``reward_net.approaches`` (those of the
    parameters given; ``section`` names where they came from in the file)."""
    if approach not in params.reward_net.approaches:
        known = ", ".join(params.reward_net.approaches)
        raise fail(f"--approach: {approach!r} is not in {section}.approaches ({known})")
