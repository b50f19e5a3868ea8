"""The calibration pipeline's report: T-REX's recipe and the thesis' set-up on standard tasks.

The calibration pipeline runs the snake pipeline's chain on Gymnasium tasks (HalfCheetah,
Hopper) in two settings, ``trex`` (T-REX's recipe) and ``thesis`` (the thesis' set-up).
This module turns one task's per-agent metric files into results: one row per agent
(:func:`agent_rows`), the true return of the demonstrations (:func:`demonstration_summary`),
the goal's verdict (:func:`goal_verdict`), and their CSV, figure and Markdown renderings.

Everything here is pure except the loader layer at the end (:func:`load_task`), which
reads a results directory and raises :class:`~snake_trex.io.FileProblem` naming the file
for every bad input. Nothing here writes a file: the command does, once all is computed.
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

SETTING_ORDER = ("trex", "thesis")
"""Settings in report order; any other setting follows, sorted by name."""

GOAL_SETTING = "trex"
"""The setting the goal is stated for (T-REX's recipe)."""

GOAL_MIN_ABOVE = 3
"""The goal: at least this many agents above the best training demonstration."""

LAST_EPISODES = 10
"""Learned return at the end of training: mean over this many last curve rows."""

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

SUMMARY_KEYS = (
    "distance_mean",
    "distance_std",
    "ground_truth_return_mean",
    "ground_truth_return_std",
)
"""Keys every protocol summary of an evaluate-policy file must hold (numbers)."""

PROTOCOLS = ("mean_action", "sampled")


# --------------------------------------------------------------------------- data


@dataclass(frozen=True)
class AgentMetrics:
    """The two protocol summaries of one agent's evaluate-policy file."""

    setting: str
    approach: str
    agent: int
    mean_action: Mapping[str, float]
    sampled: Mapping[str, float]


@dataclass(frozen=True)
class ControlMetrics:
    """The two protocol summaries of one control's evaluate-policy file."""

    kind: str
    mean_action: Mapping[str, float]
    sampled: Mapping[str, float]

    def to_dict(self) -> dict[str, float]:
        return {
            "true_return_mean_action": self.mean_action["ground_truth_return_mean"],
            "true_return_sampled": self.sampled["ground_truth_return_mean"],
            "distance_mean_action": self.mean_action["distance_mean"],
            "distance_sampled": self.sampled["distance_mean"],
        }


@dataclass(frozen=True)
class AgentRow:
    """One agent's results (returns and distances: means over the evaluation seeds)."""

    task: str
    setting: str
    approach: str
    agent: int
    true_return_mean_action: float
    true_return_sampled: float
    distance_mean_action: float
    distance_sampled: float
    learned_return_end: float

    @property
    def label(self) -> str:
        return f"{self.setting}/{self.approach}_{self.agent}"


@dataclass(frozen=True)
class DemonstrationSummary:
    """Best and mean true return of the training demonstrations and of all of them."""

    n_train: int
    n_all: int
    train_best: float
    train_mean: float
    all_best: float
    all_mean: float

    def to_dict(self) -> dict[str, float | int]:
        return asdict(self)


@dataclass(frozen=True)
class GoalVerdict:
    """The goal for one setting: ``min_above`` agents above the best training
    demonstration's true return, and every agent above the untrained control."""

    setting: str
    n_agents: int
    n_above_best_demo: int
    all_above_untrained: bool
    best_demo: float
    untrained_return: float
    min_above: int
    passed: bool
    below_untrained: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["below_untrained"] = list(self.below_untrained)
        return d

    def sentence(self) -> str:
        """The verdict as one Markdown line."""
        untrained = (
            "all above the untrained control"
            if self.all_above_untrained
            else "below the untrained control: " + ", ".join(self.below_untrained)
        )
        goal = " (the goal's setting)" if self.setting == GOAL_SETTING else ""
        outcome = "**passed**" if self.passed else "**failed**"
        return (
            f"{self.setting}{goal}: {self.n_above_best_demo} of {self.n_agents} agents above "
            f"the best training demonstration ({_fmt(self.best_demo)}); {untrained} "
            f"({_fmt(self.untrained_return)}); at least {self.min_above} above and all above "
            f"the untrained control: {outcome}"
        )


@dataclass(frozen=True)
class RankingRow:
    """How one setting's nets of one approach rank the demonstrations (means over nets)."""

    setting: str
    approach: str
    n_nets: int
    spearman_train: float
    spearman_test: float
    test_above_train: float

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class TaskInputs:
    """Everything one task's report reads, as loaded by ``load_task``
    (:mod:`snake_trex.report.calibration_files`)."""

    timesteps: Sequence[float]
    returns: Sequence[float]
    agents: Sequence[AgentMetrics]
    learned_returns: Mapping[tuple[str, str, int], Sequence[float]]
    controls: Mapping[str, ControlMetrics]
    rankings: Mapping[str, Mapping[str, Sequence[Mapping[str, Any]]]] = field(default_factory=dict)
    """setting -> approach -> one ``evaluate-ranking`` record per net."""


@dataclass(frozen=True)
class CalibrationReport:
    """One task's outputs, computed before anything is written."""

    rows: tuple[AgentRow, ...]
    demonstrations: DemonstrationSummary
    verdicts: Mapping[str, GoalVerdict]
    summary: Mapping[str, Any]
    csv_text: str
    section: str
    figure_png: bytes
    ranking: tuple[RankingRow, ...] = ()


# ------------------------------------------------------------------ pure functions


def _fmt(value: float) -> str:
    return "" if math.isnan(value) else f"{value:.2f}"


def _mean(values: Sequence[float]) -> float:
    return math.fsum(values) / len(values) if values else math.nan


def setting_key(setting: str) -> tuple[int, str]:
    """Sort key of a setting: :data:`SETTING_ORDER` first, then by name."""
    if setting in SETTING_ORDER:
        return (SETTING_ORDER.index(setting), "")
    return (len(SETTING_ORDER), setting)


def learned_return_end(learned: Sequence[float], last: int = LAST_EPISODES) -> float:
    """Mean learned return Σ r̂ of the last ``last`` episodes (NaN without episodes)."""
    return _mean([float(v) for v in list(learned)[-last:]])


def agent_rows(
    task: str,
    agents: Iterable[AgentMetrics],
    learned_returns: Mapping[tuple[str, str, int], Sequence[float]],
) -> list[AgentRow]:
    """One row per agent, ordered by setting, approach and agent.

    ``learned_returns`` maps ``(setting, approach, agent)`` to the learning curve's
    ``learned_return`` column; an agent without one gets NaN.
    """
    rows = []
    for a in agents:
        learned = learned_returns.get((a.setting, a.approach, a.agent), ())
        rows.append(
            AgentRow(
                task=task,
                setting=a.setting,
                approach=a.approach,
                agent=a.agent,
                true_return_mean_action=float(a.mean_action["ground_truth_return_mean"]),
                true_return_sampled=float(a.sampled["ground_truth_return_mean"]),
                distance_mean_action=float(a.mean_action["distance_mean"]),
                distance_sampled=float(a.sampled["distance_mean"]),
                learned_return_end=learned_return_end(learned),
            )
        )
    return sorted(rows, key=lambda r: (setting_key(r.setting), r.approach, r.agent))


def demonstration_summary(
    returns: Sequence[float], n_train: int, timesteps: Sequence[float] | None = None
) -> DemonstrationSummary:
    """Best and mean true return of the first ``n_train`` demonstrations by timestep.

    ``returns`` are in checkpoint order; with ``timesteps`` they are ordered by them
    first (a stable sort). ValueError if there are fewer than ``n_train`` of them.
    """
    values = [float(r) for r in returns]
    if timesteps is not None:
        if len(timesteps) != len(values):
            raise ValueError(f"{len(timesteps)} timesteps for {len(values)} returns")
        order = sorted(range(len(values)), key=lambda i: timesteps[i])
        values = [values[i] for i in order]
    if n_train < 1 or n_train > len(values):
        raise ValueError(f"n_train = {n_train}, but there are {len(values)} demonstrations")
    train = values[:n_train]
    return DemonstrationSummary(
        n_train=n_train,
        n_all=len(values),
        train_best=max(train),
        train_mean=_mean(train),
        all_best=max(values),
        all_mean=_mean(values),
    )


def goal_verdict(
    rows: Iterable[AgentRow],
    best_demo: float,
    untrained_return: float,
    setting: str = GOAL_SETTING,
    min_above: int = GOAL_MIN_ABOVE,
) -> GoalVerdict:
    """The goal for ``setting`` on the mean-action true return (strict comparisons)."""
    mine = [r for r in rows if r.setting == setting]
    above = [r for r in mine if r.true_return_mean_action > best_demo]
    below = [r for r in mine if not r.true_return_mean_action > untrained_return]
    all_above = not below
    return GoalVerdict(
        setting=setting,
        n_agents=len(mine),
        n_above_best_demo=len(above),
        all_above_untrained=all_above,
        best_demo=best_demo,
        untrained_return=untrained_return,
        min_above=min_above,
        passed=len(above) >= min_above and all_above,
        below_untrained=tuple(r.label for r in below),
    )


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
    lines += ["", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        cells = [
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
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines += [f"- {verdicts[s].sentence()}" for s in sorted(verdicts, key=setting_key)]
    return "\n".join(lines) + "\n"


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


def ranking_rows(
    rankings: Mapping[str, Mapping[str, Sequence[Mapping[str, Any]]]], n_train: int
) -> list[RankingRow]:
    """Per setting and approach: Spearman of ĝ with the true return on the training and
    the extrapolation demonstrations, and the fraction of extrapolation demonstrations
    whose ĝ exceeds the best training demonstration's (does R̂ extrapolate upwards?)."""
    rows = []
    for setting in sorted(rankings, key=setting_key):
        for approach in sorted(rankings[setting]):
            nets = rankings[setting][approach]
            above = []
            for net in nets:
                g = list(net["predicted_returns"])
                above.append(_mean([float(x > max(g[:n_train])) for x in g[n_train:]]))
            rows.append(
                RankingRow(
                    setting=setting,
                    approach=approach,
                    n_nets=len(nets),
                    spearman_train=_mean([float(n["spearman_train"]) for n in nets]),
                    spearman_test=_mean([float(n["spearman_test"]) for n in nets]),
                    test_above_train=_mean(above),
                )
            )
    return rows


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
        "| setting | approach | nets | Spearman train | Spearman test | test above best train |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        lines.append(
            f"| {r.setting} | {r.approach} | {r.n_nets} | {_fmt(r.spearman_train)} | "
            f"{_fmt(r.spearman_test)} | {_fmt(r.test_above_train)} |"
        )
    return lines


def build_report(task: str, inputs: TaskInputs, n_train: int) -> CalibrationReport:
    """Rows, verdicts, summary, CSV, section and figure of one task (ValueError if the
    inputs do not fit: too few demonstrations, no untrained control)."""
    demos = demonstration_summary(inputs.returns, n_train, inputs.timesteps)
    if "untrained" not in inputs.controls:
        raise ValueError("no untrained control")
    untrained = inputs.controls["untrained"].mean_action["ground_truth_return_mean"]
    rows = agent_rows(task, inputs.agents, inputs.learned_returns)
    settings = sorted({r.setting for r in rows} | {GOAL_SETTING}, key=setting_key)
    verdicts = {s: goal_verdict(rows, demos.train_best, untrained, s) for s in settings}
    summary = {
        "task": task,
        "demonstrations": demos.to_dict(),
        "controls": {kind: c.to_dict() for kind, c in sorted(inputs.controls.items())},
        "goal_setting": GOAL_SETTING,
        "goal_passed": verdicts[GOAL_SETTING].passed,
        "verdicts": {s: v.to_dict() for s, v in verdicts.items()},
    }
    ranking = ranking_rows(inputs.rankings, n_train)
    if ranking:
        summary["ranking"] = [r.to_dict() for r in ranking]
    section = render_section(task, rows, demos, inputs.controls, verdicts)
    if ranking:
        section = section + "\n".join(render_ranking(ranking)) + "\n"
    return CalibrationReport(
        rows=tuple(rows),
        demonstrations=demos,
        verdicts=verdicts,
        summary=summary,
        csv_text=format_csv(rows),
        section=section,
        figure_png=render_figure(task, rows, demos, inputs.controls),
        ranking=tuple(ranking),
    )


def summary_json(report: CalibrationReport) -> str:
    """``summary.json``'s text (sorted keys, so the same inputs give the same bytes)."""
    return json.dumps(report.summary, indent=2, sort_keys=True, allow_nan=False) + "\n"


PAGE_HEADER = """# Calibration results

The calibration pipeline (`calibration/dvc.yaml`, docs/calibration.md): the thesis' chain
on Gymnasium tasks where T-REX is known to beat its demonstrations, T-REX's recipe
(`trex`) beside the thesis' set-up (`thesis`) on the same demonstrations. Generated by the
stage `results` from each task's `section.md`; every number comes from the pipeline's
files under `calibration/results/`. True returns and x distances are means over the
evaluation seeds; the goal is stated for the mean action.
"""


def render_page(sections: Sequence[str]) -> str:
    """The calibration results page: the header and every task's section, in order."""
    return PAGE_HEADER + "".join("\n" + section for section in sections)
