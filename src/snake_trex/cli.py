"""The ``repro`` command-line interface (typer).

Sub-commands live in :mod:`snake_trex.commands`, one module per group, each with a
``register(app)`` function; they are discovered here so groups never edit each other.
"""

from __future__ import annotations

import importlib
import pkgutil

import typer

from snake_trex import commands

app = typer.Typer(
    name="repro",
    help="Regenerate and audit the snake T-REX thesis experiment.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)


@app.callback()
def _main() -> None:
    """Regenerate and audit the snake T-REX thesis experiment."""


def _register_all() -> None:
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue  # private helpers, not command groups
        module = importlib.import_module(f"{commands.__name__}.{info.name}")
        module.register(app)


_register_all()

if __name__ == "__main__":  # pragma: no cover
    app()
