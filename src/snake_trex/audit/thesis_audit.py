"""Self-audit of the thesis: its summary rows recomputed from its own rows.

Mean/Span of tables 5.1, 5.2, 5.5, 5.6 from A.4-A.7 and Mean/Max/Std of 5.3, 5.4 from
their agent rows, in exact decimals, flagging differences beyond the rounding of the
printed digits (docs/audit.md).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict
from decimal import Decimal, localcontext

from snake_trex.audit.results import AuditResult, AuditVerdict
from snake_trex.report.tables import (
    AGENT_ROWS,
    SUMMARY_SOURCES,
    Table,
    decimals_of,
)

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
