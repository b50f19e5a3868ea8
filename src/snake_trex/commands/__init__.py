"""Sub-commands of the ``repro`` CLI.

Every module in this package exposes ``register(app: typer.Typer) -> None`` and is
discovered by :mod:`snake_trex.cli`; a new command needs no edit elsewhere. Modules
import heavy dependencies (torch, mujoco, SB3) inside the command bodies so that
``repro --help`` stays fast.
"""
