"""The thesis' qualitative claims (``paper_tables/claims.yaml``) and their evaluation.

Claims are written in a small declarative language (conditions over cells, summaries and
the random-NDCG reference), evaluated here without ``eval`` (docs/audit.md).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from snake_trex.audit.random_reference import RandomNdcg
from snake_trex.audit.results import (
    ClaimResult,
    InputError,
    StrictModel,
    Verdict,
    load_yaml,
    validation_problem,
)
from snake_trex.report.tables import (
    TABLE_SPECS,
    Table,
)


class CellExpr(StrictModel):
    """``{cell: [table, row, column]}`` -- one cell."""

    cell: tuple[str, str, str]


class Selection(StrictModel):
    table: str
    rows: list[str]
    columns: list[str]


class MinOfExpr(StrictModel):
    min_of: Selection


class MaxOfExpr(StrictModel):
    max_of: Selection


class AbsDiffExpr(StrictModel):
    abs_diff: tuple[Expr, Expr]


class SubExpr(StrictModel):
    sub: tuple[Expr, Expr]


class MulExpr(StrictModel):
    mul: tuple[Expr, Expr]


class MaxExpr(StrictModel):
    max: list[Expr] = Field(min_length=1)


class RandomQuantileSpec(StrictModel):
    n: Expr
    q: float = Field(gt=0, lt=1)
    #: Average of how many independent permutations (the number of seeds averaged);
    #: an int, or the name of a table whose row count gives it.
    mean_of: int | str = 1


class RandomQuantileExpr(StrictModel):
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


class CompareCond(StrictModel):
    lhs: Expr
    op: Literal[">", ">=", "<", "<="]
    rhs: Expr


class ArgSelection(StrictModel):
    table: str
    row: str
    columns: list[str] = Field(min_length=2)


class ArgmaxCond(StrictModel):
    argmax: ArgSelection
    expect: str


class ArgminCond(StrictModel):
    argmin: ArgSelection
    expect: str


class AllCond(StrictModel):
    all: list[Condition] = Field(min_length=1)


class AnyCond(StrictModel):
    any: list[Condition] = Field(min_length=1)


Condition = Union[CompareCond, ArgmaxCond, ArgminCond, AllCond, AnyCond]  # noqa: UP007
AllCond.model_rebuild()
AnyCond.model_rebuild()


class RandomReference(StrictModel):
    n_permutations: int = Field(ge=1000)
    seed: int


class Claim(StrictModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    id: str = Field(pattern=r"^[a-z0-9_]+$")
    section: str
    quote: str = Field(min_length=10)
    reading: str = Field(min_length=10)
    assertion: Condition = Field(alias="assert")


class ClaimsFile(StrictModel):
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


def load_claims(path: Path | str) -> ClaimsFile:
    """Parse and validate ``claims.yaml``; cell references are checked against the specs."""
    path = Path(path)
    try:
        claims = ClaimsFile.model_validate(load_yaml(path))
    except ValidationError as exc:
        raise InputError(path, validation_problem(exc)) from None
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
