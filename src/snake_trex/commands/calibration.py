"""Calibration report command: one standard task's agents, demonstrations and goal verdict."""

from __future__ import annotations

import re
from pathlib import Path

import typer

from snake_trex.commands._common import PARAMS_OPTION, fail

OUTPUTS = ("agents.csv", "agents.png", "profiles.png", "summary.json", "section.md")
"""The files ``calibration-report`` writes into ``--out-dir``."""

SETTING_NAME = re.compile(r"[a-z][a-z0-9_]*")


def _declared_settings(specs: list[str]):  # type: ignore[no-untyped-def]
    """Each ``NAME=PARAMS`` of ``--setting`` as its plan (snake_trex.report.
    calibration_question), or exit 2 naming the option or the params file."""
    from snake_trex.commands._params import load_params_or_exit
    from snake_trex.preference.approaches import check_param_names
    from snake_trex.report.calibration_question import plan_settings

    declared = []
    for spec in specs:
        name, sep, path = spec.partition("=")
        if not sep or not path or not SETTING_NAME.fullmatch(name) or name == "control":
            raise fail(
                f"--setting: expected NAME=PARAMS, NAME of lower-case letters, digits and _ "
                f"(not 'control'), got {spec!r}"
            )
        p = load_params_or_exit(Path(path))
        try:
            check_param_names(p)
        except ValueError as err:
            raise fail(f"{path}: {err}") from None
        declared.append((name, p.model_dump(mode="json")))
    try:
        return plan_settings(declared)
    except ValueError as err:
        raise fail(f"--setting: {err}") from None


def calibration_report(
    results: Path = typer.Option(..., help="Results directory holding <task>/metrics, curves."),
    task: str = typer.Option(..., help="Task name, e.g. halfcheetah (a directory of --results)."),
    params: Path = PARAMS_OPTION,
    settings: list[str] = typer.Option(
        ..., "--setting", help="A setting and its params file, NAME=PARAMS (repeat)."
    ),
    references: Path | None = typer.Option(
        None,
        help="A task's results directory whose metrics/ hold the demonstrations and "
        "controls (default: --results/<task>).",
    ),
    out_dir: Path = typer.Option(..., help="Directory for agents.csv/.png, profiles.png, ..."),
) -> None:
    """Agents' true return against the demonstrations and controls; the goal's verdict;
    does the ranking approach matter (IQM, probability of improvement, profiles).

    ``--params`` gives ``data.n_train``, ``statistics`` and ``policy.table_protocol``;
    each ``--setting`` its approaches, agents, loss and recipe. Everything is read and
    computed first; on any bad input the command exits 2 naming the file or option and
    writes nothing. The outputs are then written atomically, one by one.
    """
    from snake_trex.commands._params import load_params_or_exit

    p = load_params_or_exit(params)
    if p.statistics is None:
        raise fail(
            f"{params}: statistics: required by calibration-report (the bootstrap of the "
            "IQM and of the probability of improvement)"
        )
    plans = _declared_settings(settings)
    from snake_trex.io import FileProblem, atomic_write, atomic_write_text
    from snake_trex.report.calibration import build_report, summary_json
    from snake_trex.report.calibration_files import load_task
    from snake_trex.report.calibration_question import Bootstrap

    s = p.statistics
    bootstrap = Bootstrap(s.bootstrap_reps, s.confidence, s.seed, s.profile_points)
    try:
        inputs = load_task(
            results, task, {plan.name: plan.expected() for plan in plans}, references
        )
    except FileProblem as err:
        raise fail(str(err)) from None
    try:
        report = build_report(
            task, inputs, p.data.n_train, plans, bootstrap, p.policy.table_protocol
        )
    except ValueError as err:  # too few demonstrations for data.n_train
        base = references if references is not None else results / task
        demos = base / "metrics" / "demonstrations.json"
        raise fail(f"{demos}: {err} (data.n_train of {params})") from None
    texts = {
        "agents.csv": report.csv_text,
        "summary.json": summary_json(report),
        "section.md": report.section,
    }
    for name, text in texts.items():
        atomic_write_text(out_dir / name, text)
    for name, png in (("agents.png", report.figure_png), ("profiles.png", report.profiles_png)):
        atomic_write(out_dir / name, lambda handle, data=png: handle.write(data))
    goal = report.verdicts.get(report.summary["goal_setting"])
    if goal is None:
        verdict = "no goal setting declared"
    elif goal.passed is None:
        verdict = f"{goal.setting}: not run, no verdict"
    else:
        verdict = (
            f"{goal.setting}: {goal.n_above_best_demo} of {goal.n_agents} above the best "
            f"training demonstration, goal {'passed' if goal.passed else 'failed'}"
        )
    typer.echo(f"{task}: {len(report.rows)} agents; {verdict} -> {out_dir}")


def calibration_page(
    sections: list[Path] = typer.Option(..., "--section", help="A task's section.md (repeat)."),
    out: Path = typer.Option(..., help="The results page to write."),
) -> None:
    """The calibration results page: every task's section under one header."""
    from snake_trex.io import atomic_write_text
    from snake_trex.report.calibration_page import render_page

    texts = []
    for path in sections:
        try:
            texts.append(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError) as err:
            raise fail(f"{path}: cannot read the section ({type(err).__name__})") from None
    atomic_write_text(out, render_page(texts))
    typer.echo(f"{len(texts)} sections -> {out}")


def register(app: typer.Typer) -> None:
    app.command("calibration-report")(calibration_report)
    app.command("calibration-page")(calibration_page)
