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
    lines.append("| " + " | ".join([table.label_header, *table.columns]) + " |")
    lines.append("|" + "---|" * (len(table.columns) + 1))
    for label, cells in table.rows:
        dec = [spec.decimals.get(c) if spec else None for c in table.columns]
        text = [
            format_cell(v, d) if v is not None else "-" for v, d in zip(cells, dec, strict=True)
        ]
        lines.append("| " + " | ".join([label, *text]) + " |")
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


# --------------------------------------------------------------------------- statistics


@dataclass(frozen=True)
class Summary:
    """Summary statistics of one column as the thesis prints them (chapter 5)."""

    mean: float
    span: float
    max: float
    std: float


def summary_statistics(values: Sequence[float]) -> Summary:
    """Mean, span (max - min), max and population std (ddof=0) of ``values``.

    ``ddof=0`` because it, not ``ddof=1``, reproduces the Std rows of tables 5.3/5.4.
    """
    xs = [float(v) for v in values]
    if not xs:
        raise ValueError("summary of an empty column")
    if any(not math.isfinite(v) for v in xs):
        raise ValueError(f"non-finite value in {xs}")
    n = len(xs)
    mean = math.fsum(xs) / n
    var = math.fsum((x - mean) ** 2 for x in xs) / n
    return Summary(mean=mean, span=max(xs) - min(xs), max=max(xs), std=math.sqrt(var))


def summary_rows(values: Sequence[Cell], names: Sequence[str]) -> list[Cell]:
    """Summary cells ``names`` (any of Mean, Span, Max, Std) over the non-empty ``values``.

    Returns ``None`` cells when no value is present.
    """
    present = [v for v in values if v is not None]
    if not present:
        return [None for _ in names]
    s = summary_statistics(present)
    lookup = {"Mean": s.mean, "Span": s.span, "Max": s.max, "Std": s.std}
    try:
        return [lookup[n] for n in names]
    except KeyError as exc:
        raise ValueError(f"unknown summary statistic {exc.args[0]!r}") from None


# --------------------------------------------------------------------------- builders


def _check_approaches(data: Mapping[str, Any], what: str) -> None:
    unknown = sorted(set(data) - set(APPROACHES))
    if unknown:
        raise ValueError(f"{what}: unknown approach key(s) {unknown}; use {list(APPROACHES)}")


def _seed_table_pair(
    per_seed: Mapping[str, Mapping[int, float | None]],
    constants: Mapping[str, float],
    display: Mapping[str, str],
    seed_spec: TableSpec,
    summary_spec: TableSpec,
) -> tuple[Table, Table]:
    """Per-seed table (A.x) and its Mean/Span summary (5.x); constants fill their columns."""
    _check_approaches(per_seed, seed_spec.name)
    seeds = sorted({int(s) for values in per_seed.values() for s in values})
    if not seeds:
        raise ValueError(f"{seed_spec.name}: no seeds in the results")
    by_column: dict[str, list[Cell]] = {}
    for column in seed_spec.columns:
        if column in constants:
            by_column[column] = [float(constants[column])] * len(seeds)
    for key, column in display.items():
        values = per_seed.get(key, {})
        by_column[column] = [float(values[s]) if values.get(s) is not None else None for s in seeds]
    seed_rows = [
        (str(s), [by_column[c][i] for c in seed_spec.columns]) for i, s in enumerate(seeds)
    ]
    seed_table = Table(seed_spec.name, list(seed_spec.columns), seed_rows, seed_spec.label_header)
    summary_cells: dict[str, list[Cell]] = {}
    for column in summary_spec.columns:
        if column in constants:
            # Thesis convention: seed-independent columns repeat the value in the Span row.
            summary_cells[column] = [float(constants[column])] * 2
        else:
            summary_cells[column] = summary_rows(by_column[column], ("Mean", "Span"))
    summary_table = Table(
        summary_spec.name,
        list(summary_spec.columns),
        [
            (label, [summary_cells[c][i] for c in summary_spec.columns])
            for i, label in enumerate(("Mean", "Span"))
        ],
        summary_spec.label_header,
    )
    return summary_table, seed_table


def build_ndcg_tables(
    train: Mapping[str, Mapping[int, float]],
    test: Mapping[str, Mapping[int, float]],
    n_train: int,
    n_test: int,
    best: Mapping[int, float],
    worst: Mapping[int, float],
    random: Mapping[int, float],
) -> tuple[Table, Table, Table, Table]:
    """Tables 5.1, 5.2, A.4, A.5 (section 5.1) from per-approach, per-seed NDCG scores.

    ``train[approach][seed]`` is the NDCG on the ``n_train`` training trajectories,
    ``test[approach][seed]`` on the ``n_test`` extrapolation trajectories; ``best``,
    ``worst`` and ``random`` map a list length N to the NDCG of the identity ranking,
    of the reversed ranking and the mean over random permutations
    (:func:`reference_ndcg` computes all three with :mod:`snake_trex.evaluation.metrics`).
    """
    out: list[Table] = []
    for data, n, summary, seeds in (
        (train, n_train, "table_5_1", "table_A_4"),
        (test, n_test, "table_5_2", "table_A_5"),
    ):
        for what, mapping in (("best", best), ("worst", worst), ("random", random)):
            if n not in mapping:
                raise ValueError(f"{summary}: no {what} NDCG for N={n}")
        constants = {N_COLUMN: n, "Best": best[n], "Worst": worst[n], "Random": random[n]}
        out.extend(
            _seed_table_pair(
                data, constants, NDCG_COLUMN_NAMES, TABLE_SPECS[seeds], TABLE_SPECS[summary]
            )
        )
    t51, a4, t52, a5 = out
    return t51, t52, a4, a5


def build_correlation_tables(
    pearson: Mapping[str, Mapping[int, float]],
    spearman: Mapping[str, Mapping[int, float]],
    n_trajectories: int,
) -> tuple[Table, Table, Table, Table]:
    """Tables 5.5, 5.6, A.6, A.7 (section 5.3): per-seed Pearson/Spearman coefficients
    between the predicted and the ground-truth returns of ``n_trajectories`` trajectories."""
    constants = {N_COLUMN: n_trajectories}
    t55, a6 = _seed_table_pair(
        pearson, constants, NET_COLUMN_NAMES, TABLE_SPECS["table_A_6"], TABLE_SPECS["table_5_5"]
    )
    t56, a7 = _seed_table_pair(
        spearman, constants, NET_COLUMN_NAMES, TABLE_SPECS["table_A_7"], TABLE_SPECS["table_5_6"]
    )
    return t55, t56, a6, a7


def build_policy_tables(
    per_agent: Mapping[str, Sequence[tuple[float, float] | None]],
    demo_distance_mean: float,
    demo_distance_max: float,
    demo_power_mean: float,
    demo_power_max: float,
) -> tuple[Table, Table]:
    """Tables 5.3 (power efficiency) and 5.4 (distance) of section 5.2.

    ``per_agent[approach]`` lists ``(cumulative distance, cumulative power efficiency)``
    of one evaluation trajectory per agent ``a = 0, 1, ...`` (rows ``g_a``), or ``None``
    for an agent left out (e.g. by the 1 m selection of chapter 5): its cells stay empty
    and the summaries use the agents present. The demonstration column holds the mean and
    max over the training trajectories. Summary rows: Mean, Max and population Std.
    """
    _check_approaches(per_agent, "table_5_3/table_5_4")
    n_agents = max((len(v) for v in per_agent.values()), default=0)
    if n_agents == 0:
        raise ValueError("table_5_3/table_5_4: no agents in the results")
    agent_rows = tuple(f"g_{a}" for a in range(n_agents))
    tables: list[Table] = []
    for name, index, demo_mean, demo_max in (
        ("table_5_3", 1, demo_power_mean, demo_power_max),
        ("table_5_4", 0, demo_distance_mean, demo_distance_max),
    ):
        spec = TABLE_SPECS[name]
        by_column: dict[str, list[Cell]] = {
            DEMO_COLUMN: [None] * n_agents + [float(demo_mean), float(demo_max), None]
        }
        for key, column in NET_COLUMN_NAMES.items():
            agents = list(per_agent.get(key, ()))
            values: list[Cell] = [
                None if a >= len(agents) or agents[a] is None else float(agents[a][index])
                for a in range(n_agents)
            ]
            by_column[column] = values + summary_rows(values, ("Mean", "Max", "Std"))
        labels = (*agent_rows, "Mean", "Max", "Std")
        rows = [(label, [by_column[c][i] for c in spec.columns]) for i, label in enumerate(labels)]
        tables.append(Table(name, list(spec.columns), rows, spec.label_header))
    return tables[0], tables[1]


def reference_ndcg(n: int, n_permutations: int = 10_000, seed: int = 0) -> dict[str, float]:
    """Best, Worst and Random (mean over random permutations) NDCG for a list of length N.

    Uses :mod:`snake_trex.evaluation.metrics` (imported lazily); the random mean is estimated with
    ``n_permutations`` permutations from ``numpy.random.default_rng(seed)``.
    """
    import numpy as np

    from snake_trex.evaluation import metrics

    summary = metrics.random_ndcg_summary(n, n_permutations, np.random.default_rng(seed))
    return {
        "best": float(metrics.best_ndcg(n)),
        "worst": float(metrics.worst_ndcg(n)),
        "random": float(summary.mean),
    }


def load_tables(directory: Path | str, names: Sequence[str] | None = None) -> dict[str, Table]:
    """Read ``<directory>/<name>.csv`` for every name (default: all of :data:`TABLE_SPECS`)."""
    directory = Path(directory)
    if not directory.is_dir():
        raise TableFileError(directory, "directory is missing")
    return {n: read_table_csv(directory / f"{n}.csv") for n in (names or list(TABLE_SPECS))}
