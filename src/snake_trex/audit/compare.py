"""Compare regenerated tables with the thesis' printed ones; check claims; audit the thesis.

This module ties three parts together (:func:`run_comparison` reads the files):

* **cells** (:mod:`~snake_trex.audit.tolerances`): every printed cell of tables 5.1-5.6
  and A.4-A.7 against the regenerated cell, under the tolerance that
  ``paper_tables/tolerances.yaml`` declares for its table, column and row;
* **claims** (:mod:`~snake_trex.audit.claims`): the qualitative claims of sections
  5.1-5.3 and chapter 6 (``paper_tables/claims.yaml``), judged on the regenerated
  numbers (and, as a check of their encoding, on the printed numbers);
* **self-audit** (:mod:`~snake_trex.audit.thesis_audit`): the thesis' summary rows
  recomputed from its own rows, flagging differences beyond the printed rounding.

Results and the report: :mod:`~snake_trex.audit.results`; rendering:
:mod:`~snake_trex.audit.render`; the random-NDCG reference:
:mod:`~snake_trex.audit.random_reference`.
"""

from __future__ import annotations

from pathlib import Path

from snake_trex.audit.claims import check_claims, load_claims
from snake_trex.audit.random_reference import DEFAULT_RANDOM_NDCG, RandomNdcg
from snake_trex.audit.results import AuditResult, ComparisonReport, find_provenance, load_table_dir
from snake_trex.audit.thesis_audit import audit_thesis
from snake_trex.audit.tolerances import compare_cells, load_tolerances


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
