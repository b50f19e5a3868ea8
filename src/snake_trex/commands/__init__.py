"""Sub-commands of the ``repro`` CLI.

Every module in this package exposes ``register(app: typer.Typer) -> None`` and is
discovered by :mod:`snake_trex.cli`; a new command needs no edit elsewhere. Modules
import heavy dependencies (torch, mujoco, SB3) inside the command bodies so that
``repro --help`` stays fast, and at their top only ``_common``: the CLI imports every
module here, so a top-level import is in every stage's deps (docs/pipeline.md, "What a
stage depends on"); ``_params``, ``_demonstrations`` and ``_metrics`` are imported inside
the commands that call them.
"""
