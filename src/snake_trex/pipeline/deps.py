"""Which source files can a DVC stage's command reach? (the check behind ``dvc.yaml``'s deps)

A stage runs ``repro <command> ...``. Its code is the command's function, everything the
function imports (lazy imports inside it included), and, transitively, every module
those import, at module level or inside any of their functions (an over-approximation:
a stage may reach more than one run executes, never less). Package ``__init__`` files
on the way are part of it, and so is the CLI, which imports every command module to
register it: of the *other* command modules only the module-level imports run (the
private helpers of :mod:`snake_trex.commands`, ``_*.py``, are not registered: a stage
reaches one only by importing it).
:func:`uncovered` lists the reached files that a stage's ``deps`` do not cover, so that
a stale result can never be called up to date by ``dvc repro``.
"""

from __future__ import annotations

import ast
import functools
import importlib.util
import inspect
import os
import textwrap
from collections.abc import Callable, Iterable
from pathlib import Path

PACKAGE = "snake_trex"


def _module_file(name: str) -> Path | None:
    try:
        spec = importlib.util.find_spec(name)
    except ModuleNotFoundError:  # ``pkg.module.attribute``: not a module
        return None
    if spec is None or spec.origin is None or not spec.origin.endswith(".py"):
        return None
    return Path(spec.origin).resolve()


def _imports(tree: ast.AST, current: str) -> set[str]:
    """Absolute names of the project modules imported anywhere in ``tree``."""
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parts = current.split(".")[: -node.level]
                base = ".".join([*parts, base] if base else parts)
            names.add(base)
            # ``from pkg import module`` imports a submodule
            names.update(f"{base}.{a.name}" for a in node.names)
    return {n for n in names if n == PACKAGE or n.startswith(PACKAGE + ".")}


def _with_parents(name: str) -> list[str]:
    parts = name.split(".")
    return [".".join(parts[: i + 1]) for i in range(len(parts))]


COMMANDS = f"{PACKAGE}.commands"


def _top_level(tree: ast.Module) -> ast.Module:
    body = [n for n in tree.body if isinstance(n, ast.Import | ast.ImportFrom)]
    return ast.Module(body=body, type_ignores=[])


def _is_command_module(name: str) -> bool:
    """A command module: registering it runs only its module-level imports."""
    return name.startswith(COMMANDS + ".") and not name.rsplit(".", 1)[1].startswith("_")


@functools.cache
def _file_imports(path: Path, mtime_ns: int, mod: str) -> frozenset[str]:
    """The project imports of module ``mod`` in ``path`` (its top-level ones for a command
    module), parsed once per version of the file (the generators ask for every stage)."""
    tree = ast.parse(path.read_text())
    return frozenset(_imports(_top_level(tree) if _is_command_module(mod) else tree, mod))


def reached_modules(start: Iterable[tuple[ast.AST, str]]) -> set[str]:
    """Every project module reachable from the imports in the given parsed sources."""
    todo: list[str] = []
    for tree, current in start:
        todo.extend(_imports(tree, current))
    seen: set[str] = set()
    while todo:
        name = todo.pop()
        for mod in _with_parents(name):
            if mod in seen:
                continue
            path = _module_file(mod)
            if path is None:
                continue  # a name imported from a module, not a module itself
            seen.add(mod)
            todo.extend(_file_imports(path, path.stat().st_mtime_ns, mod))
            if mod == f"{PACKAGE}.cli":  # registers every command module dynamically
                package = importlib.util.find_spec(COMMANDS)
                assert package is not None and package.submodule_search_locations
                for f in Path(next(iter(package.submodule_search_locations))).glob("*.py"):
                    if not f.stem.startswith("_"):  # as the CLI: private helpers are not
                        todo.append(f"{COMMANDS}.{f.stem}")  # registered, only imported
    return seen


def _local_calls(function: ast.AST, module: ast.Module) -> list[ast.AST]:
    """``function`` and every function of ``module`` it calls by name, transitively."""
    defs = {n.name: n for n in module.body if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef)}
    todo, seen = [function], []
    while todo:
        node = todo.pop()
        if any(node is s for s in seen):
            continue
        seen.append(node)
        for call in ast.walk(node):
            if isinstance(call, ast.Name) and call.id in defs:
                todo.append(defs[call.id])
    return seen


def command_modules(function: Callable[..., object]) -> set[str]:
    """Modules a command function reaches: the CLI, its module's top-level imports, its own
    body's imports and those of the module's functions it calls, followed transitively."""
    module = inspect.getmodule(function)
    assert module is not None and module.__file__ is not None
    tree = ast.parse(Path(module.__file__).read_text())
    body = ast.parse(textwrap.dedent(inspect.getsource(function))).body[0]
    cli = ast.parse(f"import {PACKAGE}.cli")
    start = [(cli, PACKAGE), (_top_level(tree), module.__name__)]
    start += [(node, module.__name__) for node in _local_calls(body, tree)]
    return reached_modules(start)


def module_files(modules: Iterable[str]) -> set[Path]:
    return {p for m in modules if (p := _module_file(m)) is not None}


def uncovered(files: Iterable[Path], deps: Iterable[str], root: Path) -> list[str]:
    """Files (relative to ``root``, the dvc.yaml's directory: ``../src/...`` for a pipeline in
    a subdirectory) not equal to or inside any of the ``deps`` paths."""
    dep_paths = [(root / d).resolve() for d in deps]
    missing = []
    for f in sorted(files):
        if not any(f == d or d in f.parents for d in dep_paths):
            missing.append(os.path.relpath(f, root.resolve()))
    return missing


def required_files(function: Callable[..., object]) -> set[Path]:
    """Source files a stage running ``function`` must list as deps.

    Every reached module, except the *other* command modules: the CLI imports them only to
    register their commands, so their functions cannot shape this stage's outputs (their
    module-level imports are still followed).
    """
    own = inspect.getmodule(function)
    assert own is not None
    modules = {
        m for m in command_modules(function) if m == own.__name__ or not _is_command_module(m)
    }
    return module_files(modules)


def stage_commands(cmd: str | list[str]) -> list[str]:
    """The ``repro`` sub-command names a dvc.yaml ``cmd`` runs."""
    names = []
    for line in [cmd] if isinstance(cmd, str) else cmd:
        words = line.split()
        if len(words) < 2 or words[0] != "repro":
            raise ValueError(f"cmd: expected 'repro <command> ...', got {line!r}")
        names.append(words[1])
    return names


def command_deps(name: str, pipeline_dir: Path) -> list[str]:
    """The deps of a stage running ``repro <name>``: :func:`required_files`, relative to the
    directory of its dvc.yaml (what the pipeline generators write)."""
    from snake_trex.cli import app

    callbacks = {c.name: c.callback for c in app.registered_commands}
    files = required_files(callbacks[name])  # type: ignore[arg-type]
    return sorted(os.path.relpath(f, pipeline_dir.resolve()) for f in files)
