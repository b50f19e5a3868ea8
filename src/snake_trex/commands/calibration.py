"""Calibration report command: one standard task's agents, demonstrations and goal verdict."""

from __future__ import annotations

from pathlib import Path

import typer

from snake_trex.commands._common import PARAMS_OPTION, fail

OUTPUTS = ("agents.csv", "agents.png", "summary.json", "section.md")
"""The files ``calibration-report`` writes into ``--out-dir``."""


def calibration_report(
    results: Path = typer.Option(..., help="Results directory holding <task>/metrics, curves."),
    task: str = typer.Option(..., help="Task name, e.g. halfcheetah (a directory of --results)."),
    params: Path = PARAMS_OPTION,
    out_dir: Path = typer.Option(..., help="Directory for agents.csv/.png, summary.json, md."),
) -> None:
    """Agents' true return against the demonstrations and controls; the goal's verdict.

    Everything is read and computed first; on any bad input the command exits 2 naming
    the file and writes nothing. The outputs are then written atomically, one by one.
    """
    from snake_trex.commands._params import load_params_or_exit

    p = load_params_or_exit(params)
    from snake_trex.io import FileProblem, atomic_write, atomic_write_text
    from snake_trex.report.calibration import build_report, summary_json
    from snake_trex.report.calibration_files import load_task

    try:
        inputs = load_task(results, task)
    except FileProblem as err:
        raise fail(str(err)) from None
    try:
        report = build_report(task, inputs, p.data.n_train)
    except ValueError as err:  # too few demonstrations for data.n_train
        demos = results / task / "metrics" / "demonstrations.json"
        raise fail(f"{demos}: {err} (data.n_train of {params})") from None
    texts = {
        "agents.csv": report.csv_text,
        "summary.json": summary_json(report),
        "section.md": report.section,
    }
    for name, text in texts.items():
        atomic_write_text(out_dir / name, text)
    png = report.figure_png
    atomic_write(out_dir / "agents.png", lambda handle: handle.write(png))
    goal = report.verdicts[report.summary["goal_setting"]]
    typer.echo(
        f"{task}: {len(report.rows)} agents; {goal.setting}: {goal.n_above_best_demo} of "
        f"{goal.n_agents} above the best training demonstration, goal "
        f"{'passed' if goal.passed else 'failed'} -> {out_dir}"
    )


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
