"""Compare regenerated tables with the thesis' printed ones; check claims; audit the thesis.

Three parts, all pure except for reading files (:func:`run_comparison`):

* **cells** -- every printed cell of tables 5.1-5.6 and A.4-A.7 against the regenerated
  cell, under the tolerance that ``paper_tables/tolerances.yaml`` declares for its table,
  column and row (kinds: ``exact``, ``absolute``, ``relative``, ``ratio``, ``statistical``,
  ``report_only``; each with its justification);
* **claims** -- the qualitative claims of sections 5.1-5.3 and chapter 6
  (``paper_tables/claims.yaml``), written in a small declarative language evaluated here
  (no ``eval``), judged on the regenerated numbers (and, as a check of their encoding,
  on the printed numbers);
* **self-audit** -- the thesis' summary rows (Mean/Span of 5.1, 5.2, 5.5, 5.6 from A.4-A.7;
  Mean/Max/Std of 5.3, 5.4 from their agent rows) recomputed from its own rows, flagging
  differences beyond the rounding of the printed digits.

Random-permutation NDCG comes from :mod:`snake_trex.evaluation.metrics` (imported lazily).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from decimal import Decimal, localcontext
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from snake_trex.io import YamlError, read_yaml
from snake_trex.report.tables import (
    AGENT_ROWS,
    N_COLUMN,
    SUMMARY_SOURCES,
    TABLE_SPECS,
    Table,
    TableFileError,
    decimals_of,
    read_table_csv,
)

Verdict = Literal["pass", "fail", "missing", "report"]
AuditVerdict = Literal[
    "consistent", "within_rounding", "inconsistent", "convention", "not_auditable"
]


class InputError(Exception):
    """An input file (tables, tolerances, claims, provenance) is missing or malformed."""

    def __init__(self, path: Path | str, problem: str) -> None:
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{path}: {problem}")


# =========================================================================== YAML models


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _TolBase(_Strict):
    justification: str = Field(min_length=10)


class ExactTolerance(_TolBase):
    """Equal to the printed digits: ``|regenerated - printed| <= 0.5 * 10**-decimals``."""

    kind: Literal["exact"]


class CellSource(_Strict):
    """A printed cell whose value (times ``multiplier``) is the tolerance."""

    table: str | None = None  # default: the table being compared
    row: str
    column: str | None = None  # default: the column being compared
    multiplier: float = Field(default=1.0, gt=0)


class AbsoluteTolerance(_TolBase):
    """``|regenerated - printed| <= atol`` (+ half a unit of the printed last digit)."""

    kind: Literal["absolute"]
    atol: float | None = Field(default=None, ge=0)
    atol_from: CellSource | None = None
    include_rounding: bool = True

    @model_validator(mode="after")
    def _one_source(self) -> AbsoluteTolerance:
        if (self.atol is None) == (self.atol_from is None):
            raise ValueError("give exactly one of atol and atol_from")
        return self


class RelativeTolerance(_TolBase):
    """``|regenerated - printed| <= rtol * |printed|`` (+ half a unit of the last digit)."""

    kind: Literal["relative"]
    rtol: float = Field(gt=0)
    include_rounding: bool = True


class RatioTolerance(_TolBase):
    """``min_ratio <= regenerated / printed <= max_ratio`` (e.g. an F-interval for a std)."""

    kind: Literal["ratio"]
    min_ratio: float = Field(ge=0)
    max_ratio: float = Field(gt=0)

    @model_validator(mode="after")
    def _ordered(self) -> RatioTolerance:
        if not self.min_ratio <= 1.0 <= self.max_ratio:
            raise ValueError("need min_ratio <= 1 <= max_ratio")
        return self


class StatisticalTolerance(_TolBase):
    """The *printed* value lies in the central ``coverage`` interval of NDCG over random
    permutations of a list of length N (N from column ``n_column`` of the same row)."""

    kind: Literal["statistical"]
    coverage: float = Field(gt=0, lt=1)
    n_permutations: int = Field(ge=1000)
    seed: int
    n_column: str = N_COLUMN


class ReportOnlyTolerance(_TolBase):
    """Shown, never judged (quantity not comparable between runs)."""

    kind: Literal["report_only"]


Tolerance = Annotated[
    Union[  # noqa: UP007 - discriminated union
        ExactTolerance,
        AbsoluteTolerance,
        RelativeTolerance,
        RatioTolerance,
        StatisticalTolerance,
        ReportOnlyTolerance,
    ],
    Field(discriminator="kind"),
]


class ToleranceRule(_Strict):
    """A tolerance for the cells of ``columns`` x ``rows`` (``None``: all)."""

    columns: list[str] | None = None
    rows: list[str] | None = None
    tolerance: Tolerance

    @model_validator(mode="before")
    @classmethod
    def _flatten(cls, data: Any) -> Any:
        # YAML writes the selector and the tolerance side by side in one mapping.
        if isinstance(data, dict) and "tolerance" not in data:
            data = dict(data)
            selector = {k: data.pop(k) for k in ("columns", "rows") if k in data}
            return {**selector, "tolerance": data}
        return data

    def matches(self, row: str, column: str) -> bool:
        return (self.columns is None or column in self.columns) and (
            self.rows is None or row in self.rows
        )


class TableTolerances(_Strict):
    default: Tolerance
    rules: list[ToleranceRule] = Field(default_factory=list)

    def for_cell(self, row: str, column: str) -> Tolerance:
        """First matching rule, else the table default."""
        for rule in self.rules:
            if rule.matches(row, column):
                return rule.tolerance
        return self.default


class ToleranceFile(_Strict):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    version: Literal[1]
    #: Free-form YAML anchors (shared justification texts); not interpreted.
    anchors: Any = Field(default=None, alias="x-justifications")
    tables: dict[str, TableTolerances]


# --- claims language -----------------------------------------------------------------


class CellExpr(_Strict):
    """``{cell: [table, row, column]}`` -- one cell."""

    cell: tuple[str, str, str]


class Selection(_Strict):
    table: str
    rows: list[str]
    columns: list[str]


class MinOfExpr(_Strict):
    min_of: Selection


class MaxOfExpr(_Strict):
    max_of: Selection


class AbsDiffExpr(_Strict):
    abs_diff: tuple[Expr, Expr]


class SubExpr(_Strict):
    sub: tuple[Expr, Expr]


class MulExpr(_Strict):
    mul: tuple[Expr, Expr]


class MaxExpr(_Strict):
    max: list[Expr] = Field(min_length=1)


class RandomQuantileSpec(_Strict):
    n: Expr
    q: float = Field(gt=0, lt=1)
    #: Average of how many independent permutations (the number of seeds averaged);
    #: an int, or the name of a table whose row count gives it.
    mean_of: int | str = 1


class RandomQuantileExpr(_Strict):
    """Quantile ``q`` of NDCG of random permutations (of the mean of ``mean_of`` of them)."""

    random_quantile: RandomQuantileSpec


Expr = Union[  # noqa: UP007 - recursive alias needs Union
    float,
    CellExpr,
    MinOfExpr,
    MaxOfExpr,
    AbsDiffExpr,
    SubExpr,
    MulExpr,
    MaxExpr,
    RandomQuantileExpr,
]

for _model in (AbsDiffExpr, SubExpr, MulExpr, MaxExpr, RandomQuantileSpec, RandomQuantileExpr):
    _model.model_rebuild()


class CompareCond(_Strict):
    lhs: Expr
    op: Literal[">", ">=", "<", "<="]
    rhs: Expr


class ArgSelection(_Strict):
    table: str
    row: str
    columns: list[str] = Field(min_length=2)


class ArgmaxCond(_Strict):
    argmax: ArgSelection
    expect: str


class ArgminCond(_Strict):
    argmin: ArgSelection
    expect: str


class AllCond(_Strict):
    all: list[Condition] = Field(min_length=1)


class AnyCond(_Strict):
    any: list[Condition] = Field(min_length=1)


Condition = Union[CompareCond, ArgmaxCond, ArgminCond, AllCond, AnyCond]  # noqa: UP007
AllCond.model_rebuild()
AnyCond.model_rebuild()


class RandomReference(_Strict):
    n_permutations: int = Field(ge=1000)
    seed: int


class Claim(_Strict):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    id: str = Field(pattern=r"^[a-z0-9_]+$")
    section: str
    quote: str = Field(min_length=10)
    reading: str = Field(min_length=10)
    assertion: Condition = Field(alias="assert")


class ClaimsFile(_Strict):
    version: Literal[1]
    random_reference: RandomReference
    claims: list[Claim] = Field(min_length=1)

    @model_validator(mode="after")
    def _unique_ids(self) -> ClaimsFile:
        ids = [c.id for c in self.claims]
        dupes = sorted({i for i in ids if ids.count(i) > 1})
        if dupes:
            raise ValueError(f"duplicate claim id(s) {dupes}")
        return self


# =========================================================================== results


@dataclass(frozen=True)
class CellResult:
    table: str
    row: str
    column: str
    printed: float | None
    printed_text: str
    regenerated: float | None
    kind: str
    tolerance_text: str
    verdict: Verdict
    detail: str = ""
    justification: str = ""


@dataclass(frozen=True)
class ClaimResult:
    id: str
    section: str
    quote: str
    reading: str
    verdict: Verdict
    detail: str
    printed_verdict: Verdict
    printed_detail: str


@dataclass(frozen=True)
class AuditResult:
    table: str
    row: str
    column: str
    printed: str
    recomputed: float | None
    bound: float | None
    verdict: AuditVerdict
    detail: str


@dataclass
class ComparisonReport:
    cells: list[CellResult]
    claims: list[ClaimResult]
    audit: list[AuditResult]
    provenance: dict[str, Any] | None = None
    provenance_source: str = ""
    inputs: dict[str, str] = field(default_factory=dict)

    @property
    def failed_cells(self) -> list[CellResult]:
        return [c for c in self.cells if c.verdict in ("fail", "missing")]

    @property
    def failed_claims(self) -> list[ClaimResult]:
        return [c for c in self.claims if c.verdict != "pass"]

    @property
    def passed(self) -> bool:
        """Every cell passes (or is report-only) and every claim holds."""
        return not self.failed_cells and not self.failed_claims

    def counts(self) -> dict[str, dict[str, int]]:
        out: dict[str, dict[str, int]] = {"cells": {}, "claims": {}, "audit": {}}
        for group, items in (("cells", self.cells), ("claims", self.claims), ("audit", self.audit)):
            for item in items:
                out[group][item.verdict] = out[group].get(item.verdict, 0) + 1
        return out

    def to_dict(self) -> dict[str, Any]:
        return {
            "passed": self.passed,
            "provenance": self.provenance,
            "provenance_source": self.provenance_source,
            "inputs": self.inputs,
            "counts": self.counts(),
            "cells": [asdict(c) for c in self.cells],
            "claims": [asdict(c) for c in self.claims],
            "audit": [asdict(a) for a in self.audit],
        }


# =========================================================================== random NDCG


class RandomNdcg:
    """NDCG of uniformly random rankings of N items, via :mod:`snake_trex.evaluation.metrics`.

    ``samples(n, n_permutations, seed, mean_of)`` draws ``n_permutations * mean_of``
    permutations from ``numpy.random.default_rng(seed)`` and averages them in groups of
    ``mean_of`` (the distribution of a mean over ``mean_of`` random rankings). Cached.
    """

    def __init__(self, sampler: Callable[[int, int, int], Sequence[float]] | None = None) -> None:
        self._sampler = sampler or _metrics_sampler
        self._cache: dict[tuple[int, int, int], Any] = {}

    def samples(self, n: int, n_permutations: int, seed: int, mean_of: int = 1) -> Any:
        import numpy as np

        key = (n, n_permutations * mean_of, seed)
        if key not in self._cache:
            self._cache[key] = np.asarray(self._sampler(*key), dtype=float)
        draws = self._cache[key]
        return draws.reshape(n_permutations, mean_of).mean(axis=1)

    def quantile(self, n: int, q: float, n_permutations: int, seed: int, mean_of: int = 1) -> float:
        import numpy as np

        return float(np.quantile(self.samples(n, n_permutations, seed, mean_of), q))

    def interval(
        self, n: int, coverage: float, n_permutations: int, seed: int
    ) -> tuple[float, float, float]:
        """Central ``coverage`` interval and mean of single-permutation NDCG."""
        import numpy as np

        s = self.samples(n, n_permutations, seed)
        lo, hi = np.quantile(s, [(1 - coverage) / 2, (1 + coverage) / 2])
        return float(lo), float(hi), float(s.mean())


def _metrics_sampler(n: int, count: int, seed: int) -> Sequence[float]:
    """``count`` NDCG values of random permutations of length ``n`` (snake_trex.evaluation.metrics),
    drawn in chunks of 5000 from ``numpy.random.default_rng(seed)`` to bound memory."""
    import numpy as np

    from snake_trex.evaluation import metrics

    rng = np.random.default_rng(seed)
    chunks = [
        metrics.random_ndcg_samples(n, min(5000, count - start), rng)
        for start in range(0, count, 5000)
    ]
    return np.concatenate(chunks)


#: Shared cache of random-permutation NDCG (deterministic given n, count and seed).
DEFAULT_RANDOM_NDCG = RandomNdcg()


# =========================================================================== loading


def _load_yaml(path: Path) -> Any:
    try:
        return read_yaml(path, mapping=True)
    except YamlError as exc:
        raise InputError(path, str(exc).removeprefix(f"{path}: ")) from None


def _validation_problem(exc: ValidationError) -> str:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    more = f" (+{exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
    return f"{loc}: {err['msg']}{more}"


def load_tolerances(path: Path | str, paper: Mapping[str, Table] | None = None) -> ToleranceFile:
    """Parse and validate ``tolerances.yaml``; :class:`InputError` naming file and key.

    Checks that every table of :data:`TABLE_SPECS` has an entry, and that every rule's
    columns/rows and every ``atol_from`` cell exist (in ``paper`` when given).
    """
    path = Path(path)
    try:
        tol = ToleranceFile.model_validate(_load_yaml(path))
    except ValidationError as exc:
        raise InputError(path, _validation_problem(exc)) from None
    unknown = sorted(set(tol.tables) - set(TABLE_SPECS))
    missing = sorted(set(TABLE_SPECS) - set(tol.tables))
    if unknown:
        raise InputError(path, f"tables: unknown table(s) {unknown}")
    if missing:
        raise InputError(path, f"tables: no tolerances for {missing}")
    for name, entry in tol.tables.items():
        spec = TABLE_SPECS[name]
        for i, rule in enumerate(entry.rules):
            where = f"tables.{name}.rules.{i}"
            bad_cols = [c for c in rule.columns or [] if c not in spec.columns]
            bad_rows = [r for r in rule.rows or [] if r not in spec.rows]
            if bad_cols:
                raise InputError(path, f"{where}: unknown column(s) {bad_cols}")
            if bad_rows:
                raise InputError(path, f"{where}: unknown row(s) {bad_rows}")
            t = rule.tolerance
            if isinstance(t, AbsoluteTolerance) and t.atol_from is not None and paper is not None:
                src = t.atol_from
                table = paper.get(src.table or name)
                if table is None:
                    raise InputError(path, f"{where}.atol_from: unknown table {src.table!r}")
                for column in [src.column] if src.column else rule.columns or spec.columns:
                    if not table.has(src.row, column) or table.get(src.row, column) is None:
                        raise InputError(
                            path,
                            f"{where}.atol_from: no printed cell {table.name}/{src.row}/{column}",
                        )
    return tol


def load_claims(path: Path | str) -> ClaimsFile:
    """Parse and validate ``claims.yaml``; cell references are checked against the specs."""
    path = Path(path)
    try:
        claims = ClaimsFile.model_validate(_load_yaml(path))
    except ValidationError as exc:
        raise InputError(path, _validation_problem(exc)) from None
    for claim in claims.claims:
        for table, row, column in _references(claim.assertion):
            spec = TABLE_SPECS.get(table)
            problem = None
            if spec is None:
                problem = f"unknown table {table!r}"
            elif row is not None and row not in spec.rows:
                problem = f"unknown row {row!r} of {table}"
            elif column is not None and column not in spec.columns:
                problem = f"unknown column {column!r} of {table}"
            if problem:
                raise InputError(path, f"claim {claim.id}: {problem}")
    return claims


def _references(node: Any) -> list[tuple[str, str | None, str | None]]:
    """All (table, row, column) referenced by a condition/expression (for validation)."""
    out: list[tuple[str, str | None, str | None]] = []
    if isinstance(node, CellExpr):
        out.append(node.cell)
    elif isinstance(node, MinOfExpr | MaxOfExpr):
        sel = node.min_of if isinstance(node, MinOfExpr) else node.max_of
        out += [(sel.table, r, c) for r in sel.rows for c in sel.columns]
    elif isinstance(node, ArgmaxCond | ArgminCond):
        sel = node.argmax if isinstance(node, ArgmaxCond) else node.argmin
        out += [(sel.table, sel.row, c) for c in [*sel.columns, node.expect]]
    elif isinstance(node, RandomQuantileExpr):
        out += _references(node.random_quantile.n)
        if isinstance(node.random_quantile.mean_of, str):
            out.append((node.random_quantile.mean_of, None, None))
    elif isinstance(node, BaseModel):
        for value in node.__dict__.values():
            items = value if isinstance(value, list | tuple) else [value]
            for item in items:
                out += _references(item)
    return out


def load_table_dir(directory: Path | str, what: str) -> dict[str, Table]:
    """All tables of :data:`TABLE_SPECS` from ``directory`` (``InputError`` if absent/bad)."""
    directory = Path(directory)
    if not directory.is_dir():
        raise InputError(directory, f"{what} directory is missing")
    tables: dict[str, Table] = {}
    for name in TABLE_SPECS:
        try:
            tables[name] = read_table_csv(directory / f"{name}.csv")
        except TableFileError as exc:
            raise InputError(exc.path, exc.problem) from None
    return tables


def find_provenance(directory: Path | str) -> tuple[dict[str, Any] | None, str]:
    """``<directory>/provenance.json`` if present (``InputError`` if malformed)."""
    from snake_trex.pipeline.provenance import read_provenance

    path = Path(directory) / "provenance.json"
    if not path.is_file():
        return None, f"{path} (not found)"
    try:
        return read_provenance(path), str(path)
    except ValueError as exc:
        raise InputError(path, str(exc).split(": ", 1)[-1]) from None


# =========================================================================== cells


def _half_unit(text: str) -> float:
    return 0.5 * 10.0 ** (-decimals_of(text))


def _within(diff: float, bound: float) -> bool:
    return diff <= bound * (1 + 1e-9) + 1e-15


def judge_cell(
    tol: Tolerance,
    printed: float,
    printed_text: str,
    regenerated: float,
    *,
    table: str,
    row: str,
    column: str,
    paper: Mapping[str, Table],
    regen_table: Table,
    random_ndcg: RandomNdcg,
) -> tuple[Verdict, str, str]:
    """Verdict, tolerance text and detail for one cell with both values present."""
    diff = abs(regenerated - printed)
    if isinstance(tol, ExactTolerance):
        half = _half_unit(printed_text)
        ok = _within(diff, half)
        return ("pass" if ok else "fail"), f"exact to printed digits (±{half:g})", f"|Δ|={diff:.3g}"
    if isinstance(tol, AbsoluteTolerance):
        rounding = _half_unit(printed_text) if tol.include_rounding else 0.0
        if tol.atol is not None:
            base, how = tol.atol, f"{tol.atol:g}"
        else:
            src = tol.atol_from
            assert src is not None
            ref_table = paper[src.table or table]
            ref_col = src.column or column
            ref = ref_table.get(src.row, ref_col)
            if ref is None:
                return (
                    "report",
                    "no printed reference",
                    f"{ref_table.name}/{src.row}/{ref_col} empty",
                )
            base = src.multiplier * abs(ref)
            mult = "" if src.multiplier == 1 else f"{src.multiplier:g}×"
            how = f"{mult}printed {src.row} {ref:g}"
        bound = base + rounding
        text = f"|Δ| ≤ {bound:.4g} ({how}" + (f" + {rounding:g} rounding)" if rounding else ")")
        return ("pass" if _within(diff, bound) else "fail"), text, f"|Δ|={diff:.4g}"
    if isinstance(tol, RelativeTolerance):
        rounding = _half_unit(printed_text) if tol.include_rounding else 0.0
        bound = tol.rtol * abs(printed) + rounding
        text = f"|Δ| ≤ {tol.rtol:g}×|printed| = {bound:.4g}"
        return ("pass" if _within(diff, bound) else "fail"), text, f"|Δ|={diff:.4g}"
    if isinstance(tol, RatioTolerance):
        text = f"{tol.min_ratio:.3g} ≤ regenerated/printed ≤ {tol.max_ratio:.3g}"
        if printed == 0:
            return "report", text, "printed value is 0: ratio undefined"
        ratio = regenerated / printed
        ok = tol.min_ratio * (1 - 1e-9) <= ratio <= tol.max_ratio * (1 + 1e-9)
        return ("pass" if ok else "fail"), text, f"ratio={ratio:.3g}"
    if isinstance(tol, StatisticalTolerance):
        n_value = regen_table.get(row, tol.n_column) if regen_table.has(row, tol.n_column) else None
        if n_value is None:
            n_value = paper[table].get(row, tol.n_column)
        if n_value is None or n_value != int(n_value) or n_value < 2:
            return "missing", "statistical", f"no valid N in column {tol.n_column!r}"
        n = int(n_value)
        lo, hi, mean = random_ndcg.interval(n, tol.coverage, tol.n_permutations, tol.seed)
        ok = lo <= printed <= hi
        text = (
            f"printed in central {tol.coverage:.0%} of random-permutation NDCG, N={n}: "
            f"[{lo:.4f}, {hi:.4f}]"
        )
        detail = f"E[random NDCG]≈{mean:.4f} ({tol.n_permutations} permutations, seed {tol.seed})"
        return ("pass" if ok else "fail"), text, detail
    return "report", "report only", ""


def compare_cells(
    paper: Mapping[str, Table],
    regenerated: Mapping[str, Table],
    tolerances: ToleranceFile,
    random_ndcg: RandomNdcg,
) -> list[CellResult]:
    """One :class:`CellResult` per printed (or regenerated-only) cell of every table."""
    results: list[CellResult] = []
    for name in TABLE_SPECS:
        p_table, r_table = paper[name], regenerated[name]
        entry = tolerances.tables[name]
        labels = p_table.row_labels + [r for r in r_table.row_labels if r not in p_table.row_labels]
        for row in labels:
            for column in p_table.columns:
                printed = p_table.get(row, column) if p_table.has(row, column) else None
                regen = r_table.get(row, column) if r_table.has(row, column) else None
                if printed is None and regen is None:
                    continue
                tol = entry.for_cell(row, column)
                base = {
                    "table": name,
                    "row": row,
                    "column": column,
                    "printed": printed,
                    "printed_text": p_table.text.get((row, column), ""),
                    "regenerated": regen,
                    "kind": tol.kind,
                    "justification": tol.justification,
                }
                if printed is None:
                    base["kind"] = "not_printed"
                    results.append(
                        CellResult(**base, tolerance_text="not in the thesis", verdict="report")
                    )
                    continue
                if regen is None and tol.kind == "report_only":
                    results.append(
                        CellResult(
                            **base,
                            tolerance_text="report only",
                            verdict="report",
                            detail="no regenerated value",
                        )
                    )
                    continue
                if regen is None:
                    results.append(
                        CellResult(
                            **base,
                            tolerance_text=tol.kind,
                            verdict="missing",
                            detail="no regenerated value",
                        )
                    )
                    continue
                verdict, text, detail = judge_cell(
                    tol,
                    printed,
                    base["printed_text"],
                    regen,
                    table=name,
                    row=row,
                    column=column,
                    paper=paper,
                    regen_table=r_table,
                    random_ndcg=random_ndcg,
                )
                results.append(
                    CellResult(**base, tolerance_text=text, verdict=verdict, detail=detail)
                )
    return results


# =========================================================================== claims


class _MissingValue(Exception):
    """A referenced cell is absent or empty."""


@dataclass
class _Evaluator:
    tables: Mapping[str, Table]
    random_ndcg: RandomNdcg
    reference: RandomReference

    def cell(self, table: str, row: str, column: str) -> float:
        t = self.tables.get(table)
        if t is None or not t.has(row, column) or t.get(row, column) is None:
            raise _MissingValue(f"{table}/{row}/{column}")
        value = t.get(row, column)
        assert value is not None
        return value

    def _maybe(self, table: str, row: str, column: str) -> float | None:
        t = self.tables.get(table)
        if t is None or not t.has(row, column):
            return None
        return t.get(row, column)

    def value(self, e: Expr) -> float:
        return self.evaluate(e)[0]

    def evaluate(self, e: Expr) -> tuple[float, str]:
        """Value of an expression and a short description of what it is."""
        if isinstance(e, int | float):
            return float(e), f"{e:g}"
        if isinstance(e, CellExpr):
            table, row, column = e.cell
            return self.cell(table, row, column), f"{table}[{row}, {column}]"
        if isinstance(e, MinOfExpr | MaxOfExpr):
            sel = e.min_of if isinstance(e, MinOfExpr) else e.max_of
            # Empty cells are skipped (e.g. agents left out by the selection of chapter 5);
            # at least one cell must be present.
            vals = [
                v
                for r in sel.rows
                for c in sel.columns
                if (v := self._maybe(sel.table, r, c)) is not None
            ]
            if not vals:
                raise _MissingValue(f"every cell of {sel.table}{sel.rows}x{sel.columns}")
            word = "min" if isinstance(e, MinOfExpr) else "max"
            where = f"{word} {sel.table}[{','.join(sel.rows)}; {','.join(sel.columns)}]"
            return (min(vals) if word == "min" else max(vals)), where
        if isinstance(e, AbsDiffExpr | SubExpr | MulExpr):
            pair = (
                e.abs_diff
                if isinstance(e, AbsDiffExpr)
                else e.sub
                if isinstance(e, SubExpr)
                else e.mul
            )
            (a, da), (b, db) = self.evaluate(pair[0]), self.evaluate(pair[1])
            if isinstance(e, AbsDiffExpr):
                return abs(a - b), f"|{da} - {db}|"
            if isinstance(e, SubExpr):
                return a - b, f"({da} - {db})"
            return a * b, f"{da} * {db}"
        if isinstance(e, MaxExpr):
            parts = [self.evaluate(x) for x in e.max]
            return max(v for v, _ in parts), "max(" + ", ".join(d for _, d in parts) + ")"
        if isinstance(e, RandomQuantileExpr):
            spec = e.random_quantile
            n = self.value(spec.n)
            if n != int(n) or n < 2:
                raise _MissingValue(f"valid N (got {n})")
            mean_of = spec.mean_of
            if isinstance(mean_of, str):
                t = self.tables.get(mean_of)
                if t is None:
                    raise _MissingValue(mean_of)
                mean_of = len(t.rows)
            q = self.random_ndcg.quantile(
                int(n), spec.q, self.reference.n_permutations, self.reference.seed, mean_of
            )
            return q, f"q{spec.q:g} of mean NDCG of {mean_of} random rankings (N={int(n)})"
        raise TypeError(f"unknown expression {e!r}")  # pragma: no cover

    @staticmethod
    def show(value: float, description: str) -> str:
        literal = description == f"{value:g}"
        return description if literal else f"{description}={value:.4g}"

    def check(self, c: Condition) -> tuple[bool, str]:
        if isinstance(c, CompareCond):
            (lhs, dl), (rhs, dr) = self.evaluate(c.lhs), self.evaluate(c.rhs)
            ok = {">": lhs > rhs, ">=": lhs >= rhs, "<": lhs < rhs, "<=": lhs <= rhs}[c.op]
            return ok, f"{self.show(lhs, dl)} {c.op} {self.show(rhs, dr)}"
        if isinstance(c, ArgmaxCond | ArgminCond):
            sel = c.argmax if isinstance(c, ArgmaxCond) else c.argmin
            values = {col: self.cell(sel.table, sel.row, col) for col in sel.columns}
            sign = 1 if isinstance(c, ArgmaxCond) else -1
            best = max(values, key=lambda k: sign * values[k])
            others = [v for k, v in values.items() if k != c.expect]
            ok = c.expect in values and all(sign * values[c.expect] > sign * v for v in others)
            word = "max" if sign == 1 else "min"
            listing = ", ".join(f"{k}={v:.4g}" for k, v in values.items())
            return ok, f"arg{word} {sel.table}/{sel.row} = {best} ({listing})"
        if isinstance(c, AllCond | AnyCond):
            parts = [self.check(x) for x in (c.all if isinstance(c, AllCond) else c.any)]
            combine = all if isinstance(c, AllCond) else any
            ok = combine(p[0] for p in parts)
            return ok, "; ".join(("✓ " if p[0] else "✗ ") + p[1] for p in parts)
        raise TypeError(f"unknown condition {c!r}")  # pragma: no cover


def evaluate_claim(
    claim: Claim, tables: Mapping[str, Table], random_ndcg: RandomNdcg, reference: RandomReference
) -> tuple[Verdict, str]:
    """``(verdict, detail)`` of one claim on ``tables`` (``missing`` if a cell is absent)."""
    ev = _Evaluator(tables, random_ndcg, reference)
    try:
        ok, detail = ev.check(claim.assertion)
    except _MissingValue as exc:
        return "missing", f"missing value: {exc}"
    return ("pass" if ok else "fail"), detail


def check_claims(
    claims: ClaimsFile,
    regenerated: Mapping[str, Table],
    paper: Mapping[str, Table],
    random_ndcg: RandomNdcg,
) -> list[ClaimResult]:
    """Every claim judged on the regenerated tables (and, for reference, the printed ones)."""
    out: list[ClaimResult] = []
    for claim in claims.claims:
        verdict, detail = evaluate_claim(claim, regenerated, random_ndcg, claims.random_reference)
        p_verdict, p_detail = evaluate_claim(claim, paper, random_ndcg, claims.random_reference)
        out.append(
            ClaimResult(
                claim.id,
                claim.section,
                claim.quote,
                claim.reading,
                verdict,
                detail,
                p_verdict,
                p_detail,
            )
        )
    return out


# =========================================================================== self-audit


def _dec(text: str) -> Decimal:
    return Decimal(text.strip())


def _half(text: str) -> Decimal:
    return Decimal(5) * Decimal(10) ** (-decimals_of(text) - 1)


def _exact_mean(xs: Sequence[Decimal]) -> Decimal:
    """Mean of printed decimals at 40 digits (no binary rounding in the audit)."""
    with localcontext() as ctx:
        ctx.prec = 40
        return sum(xs) / len(xs)


def _population_std(xs: Sequence[Decimal]) -> Decimal:
    with localcontext() as ctx:
        ctx.prec = 40
        mean = sum(xs) / len(xs)
        return (sum((x - mean) ** 2 for x in xs) / len(xs)).sqrt()


def _sample_std(xs: Sequence[Decimal]) -> Decimal:
    with localcontext() as ctx:
        ctx.prec = 40
        mean = sum(xs) / len(xs)
        return (sum((x - mean) ** 2 for x in xs) / (len(xs) - 1)).sqrt()


def _grade(
    table: str,
    row: str,
    column: str,
    printed: str,
    recomputed: Decimal,
    input_half: Decimal,
    k: int,
    what: str,
) -> AuditResult:
    """Compare a recomputed statistic with the printed one.

    ``consistent``: the recomputed value rounds to the printed digits (|Δ| <= half a unit
    of the printed last digit). ``within_rounding``: |Δ| <= that half unit plus ``k`` times
    the half unit of the inputs (the most their rounding can move the statistic: k=1 for a
    mean, max or population std, 2 for a span). Otherwise ``inconsistent``.
    """
    p = _dec(printed)
    diff = abs(recomputed - p)
    own = _half(printed)
    bound = own + k * input_half
    if diff <= own:
        verdict: AuditVerdict = "consistent"
    elif diff <= bound:
        verdict = "within_rounding"
    else:
        verdict = "inconsistent"
    detail = (
        f"{what} of the rows = {float(recomputed):.6g}; |Δ|={float(diff):.2g}, "
        f"rounding bound {float(bound):.2g}"
    )
    return AuditResult(
        table, row, column, printed, float(recomputed), float(bound), verdict, detail
    )


def _joint_margin(
    values: Sequence[Decimal], input_half: Decimal, targets: Mapping[str, tuple[Decimal, Decimal]]
) -> float:
    """Largest margin t such that some unrounded rows x with |x_i - p_i| <= u - t give
    statistics within (half unit - t) of every printed target (LP; >= 0: reconcilable).

    ``targets`` maps ``Mean``/``Span``/``Max`` to (printed value, its half unit). Span and
    Max are linear once the arg-max/arg-min rows are fixed, so every choice is tried.
    """
    import numpy as np
    from scipy.optimize import linprog

    n = len(values)
    p = np.array([float(v) for v in values])
    u = float(input_half)
    best = -math.inf
    idx = range(n)
    choices = (
        [(i, j) for i in idx for j in idx if i != j]
        if "Span" in targets
        else [(i, None) for i in idx]
    )
    for i_max, j_min in choices:
        a_ub: list[np.ndarray] = []
        b_ub: list[float] = []

        def add(
            coef: np.ndarray, t_coef: float, rhs: float, a: list = a_ub, b: list = b_ub
        ) -> None:
            a.append(np.append(coef, t_coef))
            b.append(rhs)

        for k in idx:
            e = np.zeros(n)
            e[k] = 1
            add(e, 1, p[k] + u)
            add(-e, 1, u - p[k])
            if k != i_max:  # x_k <= x_max
                c = np.zeros(n)
                c[k], c[i_max] = 1, -1
                add(c, 0, 0.0)
            if j_min is not None and k != j_min:  # x_min <= x_k
                c = np.zeros(n)
                c[j_min], c[k] = 1, -1
                add(c, 0, 0.0)
        for stat, (target, half) in targets.items():
            if stat == "Mean":
                coef = np.full(n, 1 / n)
            elif stat == "Max":
                coef = np.zeros(n)
                coef[i_max] = 1
            else:
                coef = np.zeros(n)
                coef[i_max], coef[j_min] = 1, -1
            add(coef, 1, float(target) + float(half))
            add(-coef, 1, float(half) - float(target))
        cost = np.zeros(n + 1)
        cost[-1] = -1
        res = linprog(
            cost,
            A_ub=np.array(a_ub),
            b_ub=np.array(b_ub),
            bounds=[(None, None)] * n + [(-1.0, 1.0)],
            method="highs",
        )
        if res.status == 0:
            best = max(best, float(res.x[-1]))
    return best


def _joint(
    table: str,
    column: str,
    values: Sequence[Decimal],
    input_half: Decimal,
    printed: Mapping[str, str],
    individual: Sequence[AuditResult],
) -> AuditResult:
    targets = {k: (_dec(v), _half(v)) for k, v in printed.items()}
    margin = _joint_margin(values, input_half, targets)
    unit = float(min([input_half, *(h for _, h in targets.values())]))
    rel = margin / unit if math.isfinite(margin) else -math.inf
    if rel < -1e-6:
        verdict: AuditVerdict = "inconsistent"
        detail = "no unrounded rows reproduce all printed summaries"
    elif all(r.verdict == "consistent" for r in individual):
        verdict, detail = "consistent", "all summaries reproduce"
    else:
        verdict = "within_rounding"
        detail = "some unrounded rows reproduce all printed summaries"
    label = "+".join(printed)
    detail += f" (joint LP margin {rel:.2f} half-units)"
    return AuditResult(table, f"{label} (joint)", column, "", None, None, verdict, detail)


def audit_thesis(paper: Mapping[str, Table]) -> list[AuditResult]:
    """Recompute the thesis' summary rows from its own rows (exact decimal arithmetic).

    Tables 5.1, 5.2, 5.5, 5.6: Mean and Span from A.4-A.7; tables 5.3, 5.4: Mean, Max and
    population Std from the agent rows. The demonstration column (no rows printed) is
    ``not_auditable``; the Span row of a seed-independent column, which the thesis fills
    with the value itself, is ``convention``.
    """
    results: list[AuditResult] = []
    for summary_name, source_name in SUMMARY_SOURCES.items():
        summary, source = paper[summary_name], paper[source_name]
        for column in summary.columns:
            texts = [source.text.get((r, column)) for r in source.row_labels]
            if any(t is None for t in texts):
                continue
            values = [_dec(t) for t in texts if t is not None]
            u_in = max(_half(t) for t in texts if t is not None)
            col_results: list[AuditResult] = []
            printed: dict[str, str] = {}
            for stat in ("Mean", "Span"):
                ptext = summary.text.get((stat, column))
                if ptext is None:
                    continue
                if stat == "Mean":
                    rec = _exact_mean(values)
                    col_results.append(
                        _grade(summary_name, stat, column, ptext, rec, u_in, 1, "mean")
                    )
                    printed[stat] = ptext
                    continue
                rec = max(values) - min(values)
                if rec == 0 and _dec(ptext) != 0:
                    verdict: AuditVerdict = (
                        "convention" if _dec(ptext) == values[0] else "inconsistent"
                    )
                    results.append(
                        AuditResult(
                            summary_name,
                            stat,
                            column,
                            ptext,
                            0.0,
                            None,
                            verdict,
                            f"same for every seed of {source_name}: the Span row repeats the value "
                            "(span 0)",
                        )
                    )
                    continue
                col_results.append(
                    _grade(summary_name, stat, column, ptext, rec, u_in, 2, "max - min")
                )
                printed[stat] = ptext
            results += col_results
            if len(printed) == 2 and len(set(values)) > 1:
                results.append(_joint(summary_name, column, values, u_in, printed, col_results))
    for name in ("table_5_3", "table_5_4"):
        table = paper[name]
        agent_rows = [r for r in table.row_labels if r in AGENT_ROWS]
        for column in table.columns:
            texts = [table.text.get((r, column)) for r in agent_rows]
            if not agent_rows or any(t is None for t in texts):
                results.append(
                    AuditResult(
                        name,
                        "Mean/Max",
                        column,
                        "",
                        None,
                        None,
                        "not_auditable",
                        "the per-trajectory values behind this column are not printed",
                    )
                )
                continue
            values = [_dec(t) for t in texts if t is not None]
            u_in = max(_half(t) for t in texts if t is not None)
            col_results = []
            printed = {}
            for stat in ("Mean", "Max", "Std"):
                ptext = table.text.get((stat, column))
                if ptext is None:
                    continue
                if stat == "Mean":
                    rec = _exact_mean(values)
                    col_results.append(_grade(name, stat, column, ptext, rec, u_in, 1, "mean"))
                    printed[stat] = ptext
                elif stat == "Max":
                    col_results.append(
                        _grade(name, stat, column, ptext, max(values), u_in, 1, "max")
                    )
                    printed[stat] = ptext
                else:
                    res = _grade(
                        name,
                        stat,
                        column,
                        ptext,
                        _population_std(values),
                        u_in,
                        1,
                        "population std (ddof=0)",
                    )
                    sample = _sample_std(values)
                    res = AuditResult(
                        **{
                            **asdict(res),
                            "detail": res.detail
                            + f"; sample std (ddof=1) would be {float(sample):.6g}",
                        }
                    )
                    col_results.append(res)
            results += col_results
            if len(printed) == 2:
                results.append(_joint(name, column, values, u_in, printed, col_results))
    return results


# =========================================================================== driver


def run_comparison(
    paper_dir: Path | str,
    regenerated_dir: Path | str,
    tolerances_path: Path | str,
    claims_path: Path | str,
    random_ndcg: RandomNdcg | None = None,
) -> ComparisonReport:
    """Load every input (``InputError`` naming the file on any problem) and compare."""
    paper = load_table_dir(paper_dir, "paper tables")
    tolerances = load_tolerances(tolerances_path, paper)
    claims = load_claims(claims_path)
    regenerated = load_table_dir(regenerated_dir, "regenerated tables")
    provenance, source = find_provenance(regenerated_dir)
    rnd = random_ndcg or DEFAULT_RANDOM_NDCG
    return ComparisonReport(
        cells=compare_cells(paper, regenerated, tolerances, rnd),
        claims=check_claims(claims, regenerated, paper, rnd),
        audit=audit_thesis(paper),
        provenance=provenance,
        provenance_source=source,
        inputs={
            "paper_dir": str(paper_dir),
            "regenerated_dir": str(regenerated_dir),
            "tolerances": str(tolerances_path),
            "claims": str(claims_path),
        },
    )


def run_audit(paper_dir: Path | str) -> list[AuditResult]:
    """Self-audit of the printed tables in ``paper_dir``."""
    return audit_thesis(load_table_dir(paper_dir, "paper tables"))


# =========================================================================== rendering


def _fmt(value: float | None) -> str:
    return "" if value is None else f"{value:.6g}"


def _md_escape(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(_md_escape(c) for c in r) + " |" for r in rows]
    return lines


def provenance_lines(report: ComparisonReport) -> list[str]:
    if report.provenance is None:
        return [f"No provenance recorded: {report.provenance_source}"]
    out = [f"Source: {report.provenance_source}"]
    for key, value in report.provenance.items():
        if isinstance(value, dict):
            value = ", ".join(f"{k} {v}" for k, v in value.items())
        out.append(f"{key}: {value}")
    return out


def summary_line(report: ComparisonReport) -> str:
    c = report.counts()
    fmt = lambda d: ", ".join(f"{v} {k}" for k, v in sorted(d.items())) or "none"  # noqa: E731
    status = "PASS" if report.passed else "FAIL"
    return (
        f"{status}: cells {fmt(c['cells'])}; claims {fmt(c['claims'])}; "
        f"thesis audit {fmt(c['audit'])}"
    )


def failure_lines(report: ComparisonReport) -> list[str]:
    """One plain line per failing cell or claim (names table/row/column)."""
    out = [
        f"{c.verdict.upper()} {c.table} / {c.row} / {c.column}: "
        f"printed {c.printed_text or _fmt(c.printed)}, "
        f"regenerated {_fmt(c.regenerated)}, tolerance {c.tolerance_text} {c.detail}".rstrip()
        for c in report.failed_cells
    ]
    out += [
        f"{c.verdict.upper()} claim {c.id} ({c.section}): {c.detail}" for c in report.failed_claims
    ]
    return out


def _audit_rows(audit: Sequence[AuditResult]) -> list[list[str]]:
    return [
        [
            a.table,
            a.row,
            a.column,
            a.printed,
            _fmt(a.recomputed),
            _fmt(a.bound),
            a.verdict,
            a.detail,
        ]
        for a in audit
    ]


AUDIT_HEADER = ("table", "row", "column", "printed", "recomputed", "bound", "verdict", "detail")


def render_markdown(report: ComparisonReport) -> str:
    """The report file (``repro/comparison.md``)."""
    lines = ["# Thesis tables vs regenerated tables", "", "## Provenance", ""]
    lines += [f"- {line}" for line in provenance_lines(report)]
    lines += ["", "## Summary", "", summary_line(report), ""]
    fails = failure_lines(report)
    if fails:
        lines += ["Failures:", ""] + [f"- {f}" for f in fails] + [""]
    lines += ["## Cells", ""]
    lines += _md_table(
        ("table", "row", "column", "printed", "regenerated", "tolerance", "verdict", "detail"),
        [
            [
                c.table,
                c.row,
                c.column,
                c.printed_text or _fmt(c.printed),
                _fmt(c.regenerated),
                c.tolerance_text,
                c.verdict,
                c.detail,
            ]
            for c in report.cells
        ],
    )
    lines += ["", "## Claims (judged on the regenerated numbers)", ""]
    lines += _md_table(
        ("claim", "section", "reading", "verdict", "detail", "on printed numbers"),
        [
            [c.id, c.section, c.reading, c.verdict, c.detail, c.printed_verdict]
            for c in report.claims
        ],
    )
    lines += ["", "## Thesis self-audit (printed summaries vs printed rows)", ""]
    lines += _md_table(AUDIT_HEADER, _audit_rows(report.audit))
    lines += ["", "## Tolerance justifications", ""]
    groups: dict[tuple[str, str], dict[str, list[str]]] = {}
    for c in report.cells:
        if c.kind == "not_printed":
            continue
        columns = groups.setdefault((c.kind, c.justification), {}).setdefault(c.table, [])
        if c.column not in columns:
            columns.append(c.column)
    lines += _md_table(
        ("kind", "cells", "justification"),
        [
            [kind, "; ".join(f"{t}: {', '.join(cols)}" for t, cols in tables.items()), just]
            for (kind, just), tables in groups.items()
        ],
    )
    return "\n".join(lines) + "\n"


def render_json(report: ComparisonReport) -> str:
    return json.dumps(report.to_dict(), indent=2, ensure_ascii=False) + "\n"


def render_audit_markdown(audit: Sequence[AuditResult]) -> str:
    lines = ["# Thesis self-audit", "", *_md_table(AUDIT_HEADER, _audit_rows(audit))]
    return "\n".join(lines) + "\n"


def print_rich(report: ComparisonReport, console: Any) -> None:
    """Terminal rendering with :mod:`rich` (``console`` is a ``rich.console.Console``)."""
    from rich.table import Table as RichTable

    console.print("[bold]Provenance[/bold]")
    for line in provenance_lines(report):
        console.print(f"  {line}", highlight=False, markup=False)
    colour = {"pass": "green", "fail": "red", "missing": "red", "report": "dim"}
    cells = RichTable(title="Cells: printed vs regenerated", show_lines=False)
    for head in ("cell", "printed", "regenerated", "tolerance", "verdict"):
        cells.add_column(head, overflow="fold")
    for c in report.cells:
        cells.add_row(
            f"{c.table}/{c.row}/{c.column}",
            c.printed_text or _fmt(c.printed),
            _fmt(c.regenerated),
            c.tolerance_text,
            f"[{colour[c.verdict]}]{c.verdict}[/]",
        )
    console.print(cells)
    claims = RichTable(title="Claims (regenerated numbers)")
    for head in ("claim", "section", "verdict", "detail", "printed"):
        claims.add_column(head, overflow="fold")
    for cl in report.claims:
        claims.add_row(
            cl.id,
            cl.section,
            f"[{colour[cl.verdict]}]{cl.verdict}[/]",
            cl.detail,
            cl.printed_verdict,
        )
    console.print(claims)
    print_audit_rich(
        [a for a in report.audit if a.verdict != "consistent"],
        console,
        title="Thesis self-audit (non-consistent items)",
    )
    console.print(summary_line(report), highlight=False, markup=False)
    for line in failure_lines(report):
        console.print(line, highlight=False, markup=False)


def print_audit_rich(
    audit: Sequence[AuditResult], console: Any, title: str = "Thesis self-audit"
) -> None:
    from rich.table import Table as RichTable

    table = RichTable(title=title)
    for head in AUDIT_HEADER:
        table.add_column(head, overflow="fold")
    for row in _audit_rows(audit):
        table.add_row(*row)
    console.print(table)
