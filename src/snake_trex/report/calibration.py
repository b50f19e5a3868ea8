"""The calibration pipeline's report of one task: T-REX's recipe and the thesis' set-up.

The calibration pipeline (docs/calibration.md) runs the snake pipeline's chain on
Gymnasium tasks (HalfCheetah, Hopper, Swimmer) in declared settings, each a params file:
``trex`` (T-REX's recipe), ``thesis`` (the thesis' set-up) and T-REX's recipe with other
labels, tuples and losses (issue 27). :func:`build_report` turns one task's inputs (read by
:mod:`~snake_trex.report.calibration_files`) into its numbers
(:mod:`~snake_trex.report.calibration_summary`; the question "Does the ranking approach
matter?" :mod:`~snake_trex.report.calibration_question`) and their CSV, figures and
Markdown (:mod:`~snake_trex.report.calibration_render`,
:mod:`~snake_trex.report.calibration_question_render`), all in memory: the command
writes the files once everything is computed. The page over all tasks is
:mod:`~snake_trex.report.calibration_page`.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from snake_trex.report.calibration_question import (
    Answer,
    Bootstrap,
    SettingPlan,
    answer,
    arms,
)
from snake_trex.report.calibration_question_render import render_profiles, render_question
from snake_trex.report.calibration_render import (
    format_csv,
    render_figure,
    render_ranking,
    render_section,
)
from snake_trex.report.calibration_summary import (
    GOAL_SETTING,
    AgentRow,
    DemonstrationSummary,
    GoalVerdict,
    RankingRow,
    TaskInputs,
    agent_rows,
    demonstration_summary,
    goal_verdict,
    ranking_rows,
    setting_key,
)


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
    answer: Answer
    profiles_png: bytes
    ranking: tuple[RankingRow, ...] = ()


def build_report(
    task: str,
    inputs: TaskInputs,
    n_train: int,
    plans: Sequence[SettingPlan],
    bootstrap: Bootstrap,
    protocol: str,
) -> CalibrationReport:
    """Rows, verdicts, summary, CSV, section and figures of one task's declared settings
    (``plans``; an agent they declare without results is named as not run). ValueError
    if the inputs do not fit: too few demonstrations, no untrained control."""
    demos = demonstration_summary(inputs.returns, n_train, inputs.timesteps)
    if "untrained" not in inputs.controls:
        raise ValueError("no untrained control")
    untrained = inputs.controls["untrained"].mean_action["ground_truth_return_mean"]
    rows = agent_rows(task, inputs.agents, inputs.learned_returns)
    present = {(r.setting, r.approach, r.agent) for r in rows}
    verdicts = {}
    for plan in sorted(plans, key=lambda p: setting_key(p.name)):
        not_run = [
            f"{plan.name}/{a}_{i}" for a, i in plan.expected() if (plan.name, a, i) not in present
        ]
        verdicts[plan.name] = goal_verdict(
            rows, demos.train_best, untrained, plan.name, not_run=not_run
        )
    goal = verdicts.get(GOAL_SETTING)
    summary = {
        "task": task,
        "demonstrations": demos.to_dict(),
        "controls": {kind: c.to_dict() for kind, c in sorted(inputs.controls.items())},
        "goal_setting": GOAL_SETTING,
        "goal_passed": None if goal is None else goal.passed,
        "verdicts": {s: v.to_dict() for s, v in verdicts.items()},
    }
    ranking = ranking_rows(inputs.rankings, n_train)
    if ranking:
        summary["ranking"] = [r.to_dict() for r in ranking]
    the_answer = answer(
        arms(plans, rows), inputs.controls, demos.train_best, ranking, bootstrap, protocol
    )
    summary["question"] = the_answer.to_dict()
    section = render_section(task, rows, demos, inputs.controls, verdicts)
    if ranking:
        section = section + "\n".join(render_ranking(ranking)) + "\n"
    section = section + "\n".join(render_question(task, the_answer)) + "\n"
    return CalibrationReport(
        rows=tuple(rows),
        demonstrations=demos,
        verdicts=verdicts,
        summary=summary,
        csv_text=format_csv(rows),
        section=section,
        figure_png=render_figure(task, rows, demos, inputs.controls),
        answer=the_answer,
        profiles_png=render_profiles(task, the_answer),
        ranking=tuple(ranking),
    )


def summary_json(report: CalibrationReport) -> str:
    """``summary.json``'s text (sorted keys, so the same inputs give the same bytes)."""
    return json.dumps(report.summary, indent=2, sort_keys=True, allow_nan=False) + "\n"
