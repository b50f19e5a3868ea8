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
    rich_markup_mode=None,  # plain help: flags without a "<bool>" value they refuse
)


def _version(value: bool) -> None:
    if value:
        from snake_trex import __version__

        typer.echo(f"snake-trex {__version__}")
        raise typer.Exit()


@app.callback()
def _main(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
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
