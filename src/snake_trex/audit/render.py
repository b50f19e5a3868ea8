"""Rendering the comparison report: Markdown, JSON and a rich terminal table."""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

from snake_trex.audit.results import AuditResult, ComparisonReport
from snake_trex.report.markdown import markdown_table

# =========================================================================== rendering


def _fmt(value: float | None) -> str:
    return "" if value is None else f"{value:.6g}"


def _md_escape(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _md_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    return markdown_table(header, ([_md_escape(c) for c in r] for r in rows))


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
