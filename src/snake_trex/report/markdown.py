"""Markdown tables: the one writer of every report's tables (the thesis' tables as
regenerated, the comparison with the printed ones, the calibration's sections)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence


def markdown_table(header: Sequence[str], rows: Iterable[Sequence[str]]) -> list[str]:
    """A Markdown table's lines: the header, its separator (``|---|`` a column) and one
    line a row, cells as given (the caller formats and escapes them)."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cells) + " |" for cells in rows]
    return lines
