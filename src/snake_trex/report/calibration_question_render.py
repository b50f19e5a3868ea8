"""The Markdown and the figure of a task's "Does the ranking approach matter?" (from
:mod:`~snake_trex.report.calibration_question`'s :class:`Answer`; pure, the command
writes the files)."""

from __future__ import annotations

import io
import math

from snake_trex.evaluation.intervals import Interval
from snake_trex.report.calibration_question import PROTOCOLS, Answer, Arm, Comparison, trimmed
from snake_trex.report.markdown import markdown_table

LABEL_RULES = {
    "timestep": "the thesis' (timestep)",
    "return": "T-REX's (true return)",
    "noise": "D-REX's (noise level)",
}
"""How the report names an approach's label rule (``Approach.ranks_by``)."""

PROTOCOL_NAMES = {"mean_action": "mean action", "sampled": "sampled"}

TAB10 = (
    "tab:blue",
    "tab:orange",
    "tab:green",
    "tab:red",
    "tab:purple",
    "tab:brown",
    "tab:pink",
    "tab:grey",
    "tab:olive",
    "tab:cyan",
)


def _num(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{value:.2f}"


def _interval(interval: Interval) -> str:
    return f"{interval.point:.2f} [{interval.low:.2f}, {interval.high:.2f}]"


def _percent(confidence: float) -> str:
    return f"{100 * confidence:g} %"


def _agents(arm: Arm) -> str:
    n = len(arm.declared)
    if not arm.missing:
        return str(n)
    return f"{n - len(arm.missing)} of {n} run"


def _iqm_cell(answer: Answer, arm: Arm, protocol: str) -> str:
    scale = answer.scales[protocol]
    if not isinstance(scale, tuple):
        return "no scale"
    if not arm.complete:
        return "not run"
    return _interval(answer.iqm[arm.name][protocol])


def _reading(c: Comparison) -> str:
    if c.interval is None:
        return str(c.missing)
    if c.reading == "x":
        return f"{c.x} better (interval above 0.5)"
    if c.reading == "y":
        return f"{c.y} better (interval below 0.5)"
    return f"undecided: the interval contains 0.5; {c.n_x} and {c.n_y} agents are too few to decide"


def _poi(c: Comparison) -> str:
    return "n/a" if c.interval is None else _interval(c.interval)


def _scale_text(answer: Answer) -> str:
    parts = []
    for p in PROTOCOLS:
        scale = answer.scales[p]
        name = PROTOCOL_NAMES[p]
        if isinstance(scale, tuple):
            parts.append(f"{name}: untrained {scale[0]:.2f}, ground truth {scale[1]:.2f}")
        else:
            parts.append(f"{name}: no normalisation, {scale}")
    return "; ".join(parts)


def _iqm_text(answer: Answer) -> str:
    sizes = sorted({len(a.declared) for a in answer.arms if a.declared})
    parts = []
    for n in sizes:
        k = trimmed(n)
        parts.append(
            f"of {n} agents the mean of the middle {n - 2 * k}"
            if k
            else f"of {n} agents the mean of all {n}"
        )
    return "; ".join(parts)


def _tally(comparisons: tuple[Comparison, ...], what: str, level: str) -> str:
    """One sentence: how many comparisons are decided, undecided, not computed."""
    decided = [c for c in comparisons if c.reading in ("x", "y")]
    undecided = [c for c in comparisons if c.reading == "undecided"]
    missing = [c for c in comparisons if c.reading == "missing"]
    text = (
        f"Of the {len(comparisons)} {what}, {len(decided)} decided at "
        f"{level} and {len(undecided)} undecided"
    )
    if undecided:
        text += " (their intervals contain 0.5: these agents are too few to decide them)"
    if missing:
        text += f"; {len(missing)} not computed (not run or no normalisation)"
    return text + "."


def render_question(task: str, answer: Answer) -> list[str]:
    """The section's block "Does the ranking approach matter?" (Markdown lines)."""
    b = answer.bootstrap
    level = _percent(b.confidence)
    protocol = PROTOCOL_NAMES[answer.protocol]
    lines = [
        "",
        "### Does the ranking approach matter?",
        "",
        "Each arm is one approach of one setting: its label rule, its loss and its agents. "
        "Settings whose params differ only in `reward_net.approaches` and `reward_net.loss` "
        "share a recipe, named after the first of them; arms are compared only within a "
        "recipe. Scores are normalised, (R - untrained) / (ground-truth control - "
        "untrained), with the controls' true return under the same protocol "
        f"({_scale_text(answer)}). IQM: rliable's interquartile mean of an arm's scores "
        f"({_iqm_text(answer)}) with its {level} percentile stratified-bootstrap interval "
        f"({b.reps} resamples, seed {b.seed}). Above best: agents whose true return "
        f"exceeds the best training demonstration's ({answer.best_demo:.2f}). Ranking: "
        "means over the arm's nets of NDCG, Spearman and Kendall's τ of ĝ with the true "
        "return on the training (train) and extrapolation (test) demonstrations (n/a: the "
        "ranking file does not hold it, or the nets are not run).",
        "",
    ]
    header = (
        "recipe",
        "setting",
        "approach",
        "labels",
        "loss",
        "agents",
        "above best (mean action)",
        "above best (sampled)",
        f"IQM mean action [{level} CI]",
        f"IQM sampled [{level} CI]",
        "NDCG train",
        "NDCG test",
        "Spearman train",
        "Spearman test",
        "Kendall train",
        "Kendall test",
    )
    table = []
    for arm in answer.arms:
        n_run = len(arm.declared) - len(arm.missing)
        above = [
            f"{answer.above_best[arm.name][p]} of {n_run}" if n_run else "not run"
            for p in PROTOCOLS
        ]
        r = answer.ranking.get(arm.name)
        metrics = (
            [
                _num(v)
                for v in (
                    r.ndcg_train,
                    r.ndcg_test,
                    r.spearman_train,
                    r.spearman_test,
                    r.kendall_train,
                    r.kendall_test,
                )
            ]
            if r is not None
            else ["n/a"] * 6
        )
        cells = [
            arm.recipe,
            arm.setting,
            arm.approach,
            LABEL_RULES.get(arm.labels, arm.labels),
            arm.loss,
            _agents(arm),
            *above,
            *(_iqm_cell(answer, arm, p) for p in PROTOCOLS),
            *metrics,
        ]
        table.append(cells)
    lines += markdown_table(header, table)
    lines += [
        "",
        f"Probability of improvement P(X > Y): the probability that an agent of arm X has "
        f"a higher normalised score ({protocol}) than an agent of arm Y, with its {level} "
        "bootstrap interval (both arms' agents resampled). X is better where the whole "
        "interval lies above 0.5, Y where it lies below; where it contains 0.5 the agents "
        "are too few to decide.",
        "",
        "Triplet over Pair under each label rule:",
        "",
    ]
    if answer.headline:
        lines += markdown_table(
            ("recipe", "labels", "X", "Y", f"P(X > Y) [{level} CI]", "reading"),
            (
                [
                    c.recipe,
                    LABEL_RULES.get(str(c.labels), str(c.labels)),
                    c.x,
                    c.y,
                    _poi(c),
                    _reading(c),
                ]
                for c in answer.headline
            ),
        )
        lines += ["", _tally(answer.headline, "comparisons of Triplet over Pair", level)]
    else:
        lines.append("No recipe has a triplet and a pair arm under one label rule.")
    lines += ["", "Every two arms of a recipe:", ""]
    if answer.pairwise:
        lines += markdown_table(
            ("recipe", "X", "Y", f"P(X > Y) [{level} CI]", "reading"),
            ([c.recipe, c.x, c.y, _poi(c), _reading(c)] for c in answer.pairwise),
        )
        lines += ["", _tally(answer.pairwise, "comparisons between two arms", level)]
    else:
        lines.append("No recipe has two arms.")
    not_run = [a for a in answer.arms if a.missing]
    lines += [
        "",
        f"Performance profiles (`profiles.png`, {protocol}): per complete arm, the fraction "
        "of its agents with a normalised score above τ, with pointwise "
        f"{level} bootstrap bands.",
    ]
    if not_run:
        parts = [
            f"{a.name} (agents {', '.join(map(str, a.missing))})"
            if len(a.missing) < len(a.declared)
            else f"{a.name} (all {len(a.declared)} agents)"
            for a in not_run
        ]
        lines += ["", "Not run yet, so without statistics: " + "; ".join(parts) + "."]
    return lines


def render_profiles(task: str, answer: Answer) -> bytes:
    """PNG of the complete arms' performance profiles, or a figure that says why there
    are none (no arm complete, no normalisation)."""
    from snake_trex.report.profile_figure import performance_profile_png

    title = f"{task}: normalised true return ({PROTOCOL_NAMES[answer.protocol]})"
    if answer.profiles:
        names = list(answer.profiles)
        return performance_profile_png(
            answer.profiles,
            title,
            labels={n: n for n in names},
            colours={n: TAB10[i % len(TAB10)] for i, n in enumerate(names)},
        )
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scale = answer.scales[answer.protocol]
    why = f"no normalisation: {scale}" if not isinstance(scale, tuple) else "no arm has run"
    fig, ax = plt.subplots(figsize=(6.5, 2))
    ax.axis("off")
    ax.set_title(title, fontsize=10)
    ax.text(0.5, 0.5, f"No performance profile: {why}.", ha="center", va="center", wrap=True)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()
