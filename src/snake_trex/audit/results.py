"""What the audit produces: input errors, cell / claim / self-audit results, the report."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, ValidationError

from snake_trex.io import FileProblem, YamlError, read_yaml
from snake_trex.report.tables import (
    TABLE_SPECS,
    Table,
    TableFileError,
    read_table_csv,
)

Verdict = Literal["pass", "fail", "missing", "report"]
AuditVerdict = Literal[
    "consistent", "within_rounding", "inconsistent", "convention", "not_auditable"
]


class StrictModel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class InputError(FileProblem):
    """An input file (tables, tolerances, claims, provenance) is missing or malformed."""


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


# =========================================================================== loading


def load_yaml(path: Path) -> Any:
    try:
        return read_yaml(path, mapping=True)
    except YamlError as exc:
        raise InputError(path, str(exc).removeprefix(f"{path}: ")) from None


def validation_problem(exc: ValidationError) -> str:
    err = exc.errors()[0]
    loc = ".".join(str(p) for p in err["loc"])
    more = f" (+{exc.error_count() - 1} more)" if exc.error_count() > 1 else ""
    return f"{loc}: {err['msg']}{more}"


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
