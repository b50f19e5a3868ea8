"""File I/O shared by every step: one atomic writer, YAML reading, validation messages.

Every output of the pipeline is written through :func:`atomic_write`: into a temporary
file in the target's directory, flushed to disk, then moved over the target with
``os.replace``, so a reader (or an interrupted stage) never sees a half-written file and
an existing output stays untouched until the new one is complete. The file gets the
permissions of the user's umask, like a file written with ``open``.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, Any

import yaml
from pydantic import ValidationError


def _umask_mode() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return 0o666 & ~mask


def atomic_write(path: str | os.PathLike[str], write: Callable[[IO[bytes]], object]) -> None:
    """Call ``write(handle)`` on a temporary binary file, then move it over ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())
        os.chmod(tmp, _umask_mode())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write_text(path: str | os.PathLike[str], text: str) -> None:
    """Write ``text`` (UTF-8, newlines as given) to ``path`` atomically."""
    atomic_write(path, lambda handle: handle.write(text.encode("utf-8")))


def atomic_save(path: str | os.PathLike[str], save: Callable[[str], object]) -> None:
    """Atomic write for libraries that save to a file name (SB3's ``model.save``)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    os.close(fd)
    try:
        save(tmp)
        os.chmod(tmp, _umask_mode())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


class FileProblem(ValueError):
    """An input file is missing or malformed; the message names the file and the problem."""

    def __init__(self, path: str | os.PathLike[str], problem: str) -> None:
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{path}: {problem}")


class YamlError(ValueError):
    """A YAML file is missing, unreadable, not YAML, or not a mapping; the message names it."""


def _read_text(path: Path) -> str:
    """UTF-8 text of ``path``; :class:`YamlError` naming the file if it cannot be read."""
    try:
        if path.is_dir():
            raise YamlError(f"{path}: is a directory, not a file")
        if not path.is_file():
            raise YamlError(f"{path}: file does not exist")
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise YamlError(f"{path}: not UTF-8 text ({err.reason} at byte {err.start})") from None
    except OSError as err:
        raise YamlError(f"{path}: cannot read ({err.strerror or err})") from None


def read_yaml(path: str | os.PathLike[str], mapping: bool = False) -> Any:
    """Parse a YAML file; :class:`YamlError` naming the file if unreadable or malformed."""
    path = Path(path)
    text = _read_text(path)
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise YamlError(f"{path}: not valid YAML ({str(err).splitlines()[0]})") from None
    if mapping and not isinstance(data, dict):
        raise YamlError(f"{path}: top level must be a mapping, got {type(data).__name__}")
    return data


def validation_messages(err: ValidationError, source: str) -> list[str]:
    """One ``<source>: <key.path>: <problem>`` line per pydantic error."""
    lines = []
    for e in err.errors():
        key = ".".join(str(p) for p in e["loc"]) or "<root>"
        msg = "unknown key" if e["type"] == "extra_forbidden" else e["msg"]
        lines.append(f"{source}: {key}: {msg}")
    return lines
