"""Tolerances per table, column and row (``paper_tables/tolerances.yaml``) and cell verdicts.

Kinds: ``exact``, ``absolute``, ``relative``, ``ratio``, ``statistical`` and
``report_only``, each with its justification in the YAML file; :func:`judge_cell`
applies one to a printed and a regenerated cell (docs/audit.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Annotated, Any, Literal, Union

from pydantic import ConfigDict, Field, ValidationError, model_validator

from snake_trex.audit.random_reference import RandomNdcg
from snake_trex.audit.results import (
    CellResult,
    InputError,
    StrictModel,
    Verdict,
    load_yaml,
    validation_problem,
)
from snake_trex.report.tables import (
    N_COLUMN,
    TABLE_SPECS,
    Table,
    decimals_of,
)

# =========================================================================== YAML models


class _TolBase(StrictModel):
    justification: str = Field(min_length=10)


class ExactTolerance(_TolBase):
    """Equal to the printed digits: ``|regenerated - printed| <= 0.5 * 10**-decimals``."""

    kind: Literal["exact"]


class CellSource(StrictModel):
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


class ToleranceRule(StrictModel):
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


class TableTolerances(StrictModel):
    default: Tolerance
    rules: list[ToleranceRule] = Field(default_factory=list)

    def for_cell(self, row: str, column: str) -> Tolerance:
        """First matching rule, else the table default."""
        for rule in self.rules:
            if rule.matches(row, column):
                return rule.tolerance
        return self.default


class ToleranceFile(StrictModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    version: Literal[1]
    #: Free-form YAML anchors (shared justification texts); not interpreted.
    anchors: Any = Field(default=None, alias="x-justifications")
    tables: dict[str, TableTolerances]


# --- claims language -----------------------------------------------------------------


def load_tolerances(path: Path | str, paper: Mapping[str, Table] | None = None) -> ToleranceFile:
    """Parse and validate ``tolerances.yaml``; :class:`InputError` naming file and key.

    Checks that every table of :data:`TABLE_SPECS` has an entry, and that every rule's
    columns/rows and every ``atol_from`` cell exist (in ``paper`` when given).
    """
    path = Path(path)
    try:
        tol = ToleranceFile.model_validate(load_yaml(path))
    except ValidationError as exc:
        raise InputError(path, validation_problem(exc)) from None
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
