"""The calibration report's renderings of one task: ``agents.csv``, its Markdown section
and its figure (from :mod:`~snake_trex.report.calibration_summary`'s records; pure, the
command writes the files)."""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Iterable, Mapping, Sequence

from snake_trex.report.calibration_summary import (
    GOAL_SETTING,
    AgentRow,
    ControlMetrics,
    DemonstrationSummary,
    GoalVerdict,
    RankingRow,
    setting_key,
)
from snake_trex.report.markdown import markdown_table

CSV_COLUMNS = (
    "task",
    "setting",
    "approach",
    "agent",
    "true_return_mean_action",
    "true_return_sampled",
    "distance_mean_action",
    "distance_sampled",
    "learned_return_end",
)


def _fmt(value: float) -> str:
    return "" if math.isnan(value) else f"{value:.2f}"


def format_csv(rows: Iterable[AgentRow]) -> str:
    """``agents.csv``: :data:`CSV_COLUMNS`, numbers as ``.2f``, NaN as an empty cell."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for r in rows:
        cells = []
        for key in CSV_COLUMNS:
            value = getattr(r, key)
            cells.append(_fmt(value) if isinstance(value, float) else str(value))
        writer.writerow(cells)
    return buffer.getvalue()


def verdict_sentence(verdict: GoalVerdict) -> str:
    """The verdict as one Markdown line (a setting with agents not run has none)."""
    goal = " (the goal's setting)" if verdict.setting == GOAL_SETTING else ""
    if verdict.passed is None:
        run = verdict.n_agents
        missing = len(verdict.not_run)
        what = (
            "not run"
            if run == 0
            else f"not run completely ({run} of {run + missing} agents; missing "
            + ", ".join(verdict.not_run)
            + ")"
        )
        return f"{verdict.setting}{goal}: {what}; no verdict"
    untrained = (
        "all above the untrained control"
        if verdict.all_above_untrained
        else "below the untrained control: " + ", ".join(verdict.below_untrained)
    )
    outcome = "**passed**" if verdict.passed else "**failed**"
    return (
        f"{verdict.setting}{goal}: {verdict.n_above_best_demo} of {verdict.n_agents} agents "
        f"above the best training demonstration ({_fmt(verdict.best_demo)}); {untrained} "
        f"({_fmt(verdict.untrained_return)}); at least {verdict.min_above} above and all "
        f"above the untrained control: {outcome}"
    )


def render_section(
    task: str,
    rows: Sequence[AgentRow],
    demos: DemonstrationSummary,
    controls: Mapping[str, ControlMetrics],
    verdicts: Mapping[str, GoalVerdict],
) -> str:
    """The task's Markdown section: demonstrations, controls, agents and the verdicts."""
    lines = [f"## {task}", ""]
    lines.append(
        f"Training demonstrations (first {demos.n_train} of {demos.n_all} by timestep): "
        f"true return best {_fmt(demos.train_best)}, mean {_fmt(demos.train_mean)}; "
        f"all demonstrations: best {_fmt(demos.all_best)}, mean {_fmt(demos.all_mean)}."
    )
    if controls:
        parts = [
            f"{kind} {_fmt(c.mean_action['ground_truth_return_mean'])}"
            for kind, c in sorted(controls.items())
        ]
        lines += ["", "Controls, true return (mean action): " + ", ".join(parts) + "."]
    header = (
        "setting",
        "approach",
        "agent",
        "true return (mean action)",
        "true return (sampled)",
        "x distance (mean action)",
        "x distance (sampled)",
        "learned return (end)",
    )
    cells = [
        [
            r.setting,
            r.approach,
            str(r.agent),
            *(
                _fmt(v) or "n/a"
                for v in (
                    r.true_return_mean_action,
                    r.true_return_sampled,
                    r.distance_mean_action,
                    r.distance_sampled,
                    r.learned_return_end,
                )
            ),
        ]
        for r in rows
    ]
    lines += ["", *markdown_table(header, cells), ""]
    lines += [f"- {verdict_sentence(verdicts[s])}" for s in sorted(verdicts, key=setting_key)]
    return "\n".join(lines) + "\n"


def render_ranking(rows: Sequence[RankingRow]) -> list[str]:
    """The ranking block of a task's section (Markdown lines)."""
    if not rows:
        return []
    lines = [
        "",
        "Reward nets (means over nets): Spearman of ĝ with the true return on the training "
        "and on the extrapolation demonstrations, and the fraction of extrapolation "
        "demonstrations that ĝ scores above the best training one.",
        "",
    ]
    header = (
        "setting",
        "approach",
        "nets",
        "Spearman train",
        "Spearman test",
        "test above best train",
    )
    cells = [
        [
            r.setting,
            r.approach,
            str(r.n_nets),
            *(_fmt(v) for v in (r.spearman_train, r.spearman_test, r.test_above_train)),
        ]
        for r in rows
    ]
    return lines + markdown_table(header, cells)


def render_figure(
    task: str,
    rows: Sequence[AgentRow],
    demos: DemonstrationSummary,
    controls: Mapping[str, ControlMetrics],
) -> bytes:
    """PNG of every agent's true return (mean action) by setting/approach, with references."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    groups = sorted(
        {(r.setting, r.approach) for r in rows}, key=lambda g: (setting_key(g[0]), g[1])
    )
    fig, ax = plt.subplots(figsize=(max(4.0, 1.4 * len(groups) + 2.0), 4.2))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, group in enumerate(groups):
        mine = [r for r in rows if (r.setting, r.approach) == group]
        n = len(mine)
        xs = [i + (0.3 * (k / (n - 1) - 0.5) if n > 1 else 0.0) for k in range(n)]
        ax.scatter(
            xs,
            [r.true_return_mean_action for r in mine],
            color=colours[i % len(colours)],
            zorder=3,
        )
    references = [
        (demos.train_best, "best training demonstration", "tab:green", "--"),
        (demos.train_mean, "mean training demonstration", "tab:green", ":"),
    ]
    styles = {"untrained": ("grey", "-."), "ground_truth": ("black", "--")}
    for kind, c in sorted(controls.items()):
        colour, ls = styles.get(kind, ("tab:purple", "-."))
        references.append(
            (c.mean_action["ground_truth_return_mean"], f"control: {kind}", colour, ls)
        )
    for value, label, colour, ls in references:
        ax.axhline(value, color=colour, ls=ls, lw=1.0, label=label)
    ax.set_xticks(range(len(groups)), [f"{s}\n{a}" for s, a in groups])
    ax.set_xlim(-0.6, max(len(groups), 1) - 0.4)
    ax.set_ylabel("true return (mean action)")
    ax.set_title(f"{task}: agents' true return")
    ax.legend(fontsize=7, loc="best")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()
