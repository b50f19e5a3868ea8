"""Result tables of the thesis (chapter 5 and appendix A.3): layout, CSV I/O and builders.

One module shared by the thesis' tables as printed (``paper_tables/``) and the tables the
pipeline regenerates (``repro/tables/``): both use the same file names, columns and row
labels (:data:`TABLE_SPECS`), so :mod:`snake_trex.audit.compare` can put them side by side.

Pure apart from :func:`read_table_csv` / :func:`write_table`. The builders turn the
pipeline's numeric results into tables; they never compute NDCG or correlations
themselves (that is :mod:`snake_trex.evaluation.metrics`).

Conventions taken from the printed thesis (checked by ``tests/test_paper_tables.py``):

* ``Span`` is ``max - min`` over the seeds (tables 5.1, 5.2, 5.5, 5.6 vs A.4-A.7).
* ``Std`` is the *population* standard deviation (``ddof=0``) over the 5 agents: it
  reproduces every printed Std of tables 5.3/5.4 from the agent rows, the sample std
  (``ddof=1``) reproduces none (see ``paper_tables/NOTES.md``).
* Seed-independent columns (``Number of trajectories``, ``Best``, ``Worst``, ``Random``)
  repeat their value in the ``Span`` row instead of printing a span of 0; the builders
  follow that convention so that regenerated and printed cells mean the same thing.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from pathlib import Path
from typing import Any

from snake_trex.io import FileProblem, atomic_write_text
from snake_trex.report.markdown import markdown_table

Cell = float | None

#: Approach keys used in code, in the thesis' order of chapter 5.
APPROACHES: tuple[str, ...] = ("pair", "triplet", "naive_triplet")

#: Display names of the approaches in the NDCG tables (5.1, 5.2, A.4, A.5).
NDCG_COLUMN_NAMES: dict[str, str] = {
    "pair": "Pair",
    "triplet": "Triplet",
    "naive_triplet": "Naive Triplet",
}
#: Display names in the policy and correlation tables (5.3-5.6, A.6, A.7).
NET_COLUMN_NAMES: dict[str, str] = {
    "pair": "Pairnet",
    "triplet": "Tripletnet",
    "naive_triplet": "NaiveTripletnet",
}

N_COLUMN = "Number of trajectories"
#: Column of the demonstrations' statistics in tables 5.3/5.4 (printed ``τ_{t_i}``).
DEMO_COLUMN = "tau"
#: Cells printed as "-" or "_" (or left blank) are empty.
EMPTY_MARKERS: frozenset[str] = frozenset({"", "-", "_"})
#: Row labels of the 5 agents of tables 5.3/5.4 (printed ``ĝ_a^{r_p}`` / ``ĝ_a^d``).
AGENT_ROWS: tuple[str, ...] = tuple(f"g_{a}" for a in range(5))
SEED_ROWS: tuple[str, ...] = ("0", "1", "2")


class TableFileError(FileProblem):
    """A table file is missing or malformed; the message names the file and the problem."""


@dataclass(frozen=True)
class TableSpec:
    """Layout of one thesis table: columns and row labels as printed (ASCII labels)."""

    name: str
    caption: str
    label_header: str
    columns: tuple[str, ...]
    rows: tuple[str, ...]
    #: Decimals the thesis prints per column (used for Markdown output).
    decimals: Mapping[str, int] = field(default_factory=dict)
    #: Name of the table whose rows this one summarises (the self-audit), if any.
    summary_of: str | None = None


def _ndcg_spec(name: str, caption: str, rows: tuple[str, ...], header: str) -> TableSpec:
    cols = (N_COLUMN, "Best", "Worst", "Random", *NDCG_COLUMN_NAMES.values())
    dec = {c: 4 for c in cols} | {N_COLUMN: 0, "Best": 1}
    return TableSpec(name, caption, header, cols, rows, dec)


def _corr_spec(name: str, caption: str, rows: tuple[str, ...], header: str) -> TableSpec:
    cols = (N_COLUMN, *NET_COLUMN_NAMES.values())
    dec = {c: 4 for c in cols} | {N_COLUMN: 0}
    return TableSpec(name, caption, header, cols, rows, dec)


def _policy_spec(name: str, caption: str, decimals: int, demo_decimals: int) -> TableSpec:
    # Column order as printed in tables 5.3/5.4: Pairnet, NaiveTripletnet, Tripletnet.
    cols = (DEMO_COLUMN, "Pairnet", "NaiveTripletnet", "Tripletnet")
    dec = {c: decimals for c in cols} | {DEMO_COLUMN: demo_decimals}
    return TableSpec(name, caption, "Row", cols, (*AGENT_ROWS, "Mean", "Max", "Std"), dec)


_SUMMARY = ("Mean", "Span")

#: Layout of every numeric result table (the hyperparameter tables A.1-A.3 are in
#: :mod:`snake_trex.audit.paper`).
TABLE_SPECS: dict[str, TableSpec] = {
    s.name: s
    for s in (
        _ndcg_spec("table_5_1", "NDCG scores on the training data over 3 seeds", _SUMMARY, "Row"),
        _ndcg_spec("table_5_2", "NDCG scores on the test data over 3 seeds", _SUMMARY, "Row"),
        _policy_spec(
            "table_5_3", "Power Consumption for Pairnet, NaiveTripletnet, Tripletnet", 2, 2
        ),
        _policy_spec("table_5_4", "Distances for Pairnet, NaiveTripletnet and Tripletnet", 4, 2),
        _corr_spec("table_5_5", "Pearson scores, predictions vs ground truth", _SUMMARY, "Row"),
        _corr_spec("table_5_6", "Spearman scores, predictions vs ground truth", _SUMMARY, "Row"),
        _ndcg_spec("table_A_4", "NDCG scores on the training data", SEED_ROWS, "Seed"),
        _ndcg_spec("table_A_5", "NDCG scores on the extrapolation data", SEED_ROWS, "Seed"),
        _corr_spec("table_A_6", "Pearson scores, predictions vs ground truth", SEED_ROWS, "Seed"),
        _corr_spec("table_A_7", "Spearman scores, predictions vs ground truth", SEED_ROWS, "Seed"),
    )
}
#: Which per-seed table each summary table summarises (thesis appendix A.3).
SUMMARY_SOURCES: dict[str, str] = {
    "table_5_1": "table_A_4",
    "table_5_2": "table_A_5",
    "table_5_5": "table_A_6",
    "table_5_6": "table_A_7",
}
for _summary, _source in SUMMARY_SOURCES.items():
    TABLE_SPECS[_summary] = TableSpec(**{**TABLE_SPECS[_summary].__dict__, "summary_of": _source})


@dataclass
class Table:
    """A table: ``rows`` is a list of ``(label, cells)`` with one cell per column.

    ``text`` keeps the cell strings as read from a CSV (for the printed precision);
    it is empty for tables built in memory.
    """

    name: str
    columns: list[str]
    rows: list[tuple[str, list[Cell]]]
    label_header: str = "Row"
    text: dict[tuple[str, str], str] = field(default_factory=dict)

    @property
    def row_labels(self) -> list[str]:
        return [label for label, _ in self.rows]

    def get(self, row: str, column: str) -> Cell:
        """Cell value; ``KeyError`` naming the table if the row or column is unknown."""
        try:
            j = self.columns.index(column)
        except ValueError:
            raise KeyError(f"{self.name}: no column {column!r}") from None
        for label, cells in self.rows:
            if label == row:
                return cells[j]
        raise KeyError(f"{self.name}: no row {row!r}")

    def has(self, row: str, column: str) -> bool:
        return column in self.columns and row in self.row_labels

    def column(self, column: str, rows: Sequence[str] | None = None) -> list[Cell]:
        """Cells of one column, for the given rows (default: all rows)."""
        wanted = self.row_labels if rows is None else list(rows)
        return [self.get(r, column) for r in wanted]

    def decimals(self, row: str, column: str) -> int | None:
        """Decimals of the cell as written in the source CSV (``None`` if not read/empty)."""
        raw = self.text.get((row, column))
        return None if raw is None else decimals_of(raw)

    def with_cell(self, row: str, column: str, value: Cell) -> Table:
        """Copy with one cell replaced (used by tests and to plant inconsistencies)."""
        j = self.columns.index(column)
        rows = [
            (label, [value if (label == row and k == j) else c for k, c in enumerate(cells)])
            for label, cells in self.rows
        ]
        if row not in self.row_labels:
            raise KeyError(f"{self.name}: no row {row!r}")
        text = {k: v for k, v in self.text.items() if k != (row, column)}
        if value is not None:
            text[(row, column)] = repr(float(value))
        return Table(self.name, list(self.columns), rows, self.label_header, text)


def decimals_of(text: str) -> int:
    """Number of digits after the decimal point of a printed number ("0.1230" -> 4)."""
    t = text.strip().lower()
    if "e" in t:
        d = Decimal(t)
        exp = d.as_tuple().exponent
        return max(0, -exp) if isinstance(exp, int) else 0
    return len(t.split(".", 1)[1]) if "." in t else 0


def parse_cell(text: str) -> Cell:
    """Parse a cell: empty markers -> ``None``; otherwise a finite float (``ValueError``)."""
    t = text.strip()
    if t in EMPTY_MARKERS:
        return None
    try:
        Decimal(t)
    except InvalidOperation:
        raise ValueError(f"non-numeric cell {text!r}") from None
    value = float(t)
    if not math.isfinite(value):
        raise ValueError(f"non-finite cell {text!r}")
    return value


def read_table_csv(path: Path | str, spec: TableSpec | None = None) -> Table:
    """Read and validate a table CSV; raise :class:`TableFileError` naming file and problem.

    The table name is the file stem (``table_5_1.csv`` -> ``table_5_1``); its spec defaults
    to ``TABLE_SPECS[name]``. Columns must match the spec exactly (order free); rows may be
    fewer or more than printed (the comparison reports missing and extra rows).
    """
    path = Path(path)
    name = path.stem
    if spec is None:
        spec = TABLE_SPECS.get(name)
    if not path.is_file():
        raise TableFileError(path, "file is missing")
    try:
        content = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise TableFileError(path, f"cannot be read ({exc})") from None
    lines = [row for row in csv.reader(io.StringIO(content)) if any(c.strip() for c in row)]
    if not lines:
        raise TableFileError(path, "file is empty")
    header = [h.strip() for h in lines[0]]
    if len(header) < 2:
        raise TableFileError(path, "header needs a label column and at least one data column")
    label_header, columns = header[0], header[1:]
    if len(set(columns)) != len(columns):
        raise TableFileError(path, f"duplicate column names in header {columns}")
    if spec is not None:
        unknown = [c for c in columns if c not in spec.columns]
        missing = [c for c in spec.columns if c not in columns]
        if unknown:
            raise TableFileError(
                path, f"unknown column(s) {unknown}; expected {list(spec.columns)}"
            )
        if missing:
            raise TableFileError(path, f"missing column(s) {missing}")
    if len(lines) < 2:
        raise TableFileError(path, "no data rows")
    rows: list[tuple[str, list[Cell]]] = []
    text: dict[tuple[str, str], str] = {}
    for lineno, raw in enumerate(lines[1:], start=2):
        if len(raw) != len(header):
            raise TableFileError(
                path, f"line {lineno}: {len(raw)} fields, header has {len(header)} (ragged row)"
            )
        label = raw[0].strip()
        if not label:
            raise TableFileError(path, f"line {lineno}: empty row label")
        if label in (r for r, _ in rows):
            raise TableFileError(path, f"line {lineno}: duplicate row label {label!r}")
        cells: list[Cell] = []
        for column, cell_text in zip(columns, raw[1:], strict=True):
            try:
                value = parse_cell(cell_text)
            except ValueError as exc:
                raise TableFileError(path, f"line {lineno}, column {column!r}: {exc}") from None
            cells.append(value)
            if value is not None:
                text[(label, column)] = cell_text.strip()
        rows.append((label, cells))
    table = Table(name, columns, rows, label_header, text)
    if spec is not None and columns != list(spec.columns):
        table = reorder_columns(table, spec.columns)
    return table


def reorder_columns(table: Table, columns: Sequence[str]) -> Table:
    """Copy of ``table`` with its columns in the given order."""
    idx = [table.columns.index(c) for c in columns]
    rows = [(label, [cells[i] for i in idx]) for label, cells in table.rows]
    return Table(table.name, list(columns), rows, table.label_header, dict(table.text))


def format_cell(value: Cell, decimals: int | None = None) -> str:
    """CSV/Markdown text of a cell: full precision (``repr``) unless ``decimals`` given."""
    if value is None:
        return ""
    if decimals is None:
        return repr(float(value))
    return f"{value:.{decimals}f}"


def table_to_csv(table: Table) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow([table.label_header, *table.columns])
    for label, cells in table.rows:
        writer.writerow([label, *(format_cell(c) for c in cells)])
    return buf.getvalue()


def table_to_markdown(table: Table, provenance: Mapping[str, Any] | None = None) -> str:
    """Markdown rendering, numbers rounded to the digits the thesis prints for that column."""
    spec = TABLE_SPECS.get(table.name)
    lines = [f"# {table.name}" + (f": {spec.caption}" if spec else ""), ""]
    if provenance:
        lines += ["Provenance: " + ", ".join(f"{k}={v}" for k, v in provenance.items()), ""]
    dec = [spec.decimals.get(c) if spec else None for c in table.columns]
    rows = (
        [
            label,
            *(format_cell(v, d) if v is not None else "-" for v, d in zip(cells, dec, strict=True)),
        ]
        for label, cells in table.rows
    )
    lines += markdown_table([table.label_header, *table.columns], rows)
    return "\n".join(lines) + "\n"


def write_table(
    table: Table,
    csv_path: Path | str,
    md_path: Path | str | None = None,
    provenance: Mapping[str, Any] | None = None,
) -> None:
    """Write ``table`` as CSV (full precision) and optionally Markdown, each atomically.

    ``provenance`` (from :func:`snake_trex.pipeline.provenance.collect_provenance`) goes in the
    Markdown header only; the CSV stays a plain table so it parses like the printed ones.
    """
    atomic_write_text(csv_path, table_to_csv(table))
    if md_path is not None:
        atomic_write_text(md_path, table_to_markdown(table, provenance))
