"""Across tasks: does ranking quality predict RL success? (issue 28, item 5)"""

from __future__ import annotations

import dataclasses
import os
import re
from pathlib import Path

import typer

from snake_trex.commands._common import fail

TASK_NAME = re.compile(r"[a-z][a-z0-9_]*")


def _tasks(specs: list[str]) -> list[tuple[str, Path]]:
    """Each ``NAME=DIR`` of ``--task``, or exit 2 naming the option."""
    out = []
    for spec in specs:
        name, sep, path = spec.partition("=")
        if not sep or not path or not TASK_NAME.fullmatch(name):
            raise fail(
                f"--task: expected NAME=DIR, NAME of lower-case letters, digits and _, got {spec!r}"
            )
        if name in (n for n, _ in out):
            raise fail(f"--task: {name!r} is given twice")
        out.append((name, Path(path)))
    return out


def ranking_vs_rl(
    tasks: list[str] = typer.Option(
        ..., "--task", help="A calibration task and its results directory, NAME=DIR (repeat)."
    ),
    snake_params: Path | None = typer.Option(
        None, help="The snake's params file (approaches, agents, policy.min_distance)."
    ),
    snake_ranking: Path | None = typer.Option(None, help="The snake's evaluate-ranking file."),
    snake_metrics: Path | None = typer.Option(
        None, help="The snake's metrics directory (policy/, control/untrained.json)."
    ),
    out: Path = typer.Option(..., help="The Markdown page to write."),
    figure: Path = typer.Option(..., help="The PNG figure to write (linked from --out)."),
) -> None:
    """Per arm (approach of a setting of a task): its nets' Spearman, NDCG and Kendall's τ
    on the extrapolation demonstrations against the fraction of its agents passing.

    A calibration task's DIR holds its report's summary.json and its ranking/*.json. The
    snake (optional; all three --snake-* or none) is the main pipeline's ranking file and
    evaluations, with study 2's walking criterion. Everything is read and computed first;
    a missing or malformed file exits 2 naming it and writes nothing.
    """
    snake = (snake_params, snake_ranking, snake_metrics)
    if any(s is not None for s in snake) and not all(s is not None for s in snake):
        raise fail("--snake-params, --snake-ranking, --snake-metrics: give all three or none")
    from snake_trex.io import FileProblem, atomic_write, atomic_write_text
    from snake_trex.report.ranking_vs_rl import correlations, rows
    from snake_trex.report.ranking_vs_rl_files import load_calibration_task, load_snake
    from snake_trex.report.ranking_vs_rl_render import render_figure, render_markdown

    declared = _tasks(tasks)
    try:
        loaded = [load_calibration_task(name, directory) for name, directory in declared]
        if snake_params is not None and snake_ranking is not None and snake_metrics is not None:
            from snake_trex.commands._params import load_params_or_exit

            p = load_params_or_exit(snake_params)
            if p.env.task != "snake":
                raise fail(f"{snake_params}: env.task is {p.env.task!r}, not the snake")
            snake_files = load_snake(
                snake_ranking,
                snake_metrics,
                p.reward_net.approaches,
                p.policy.agents,
                p.policy.min_distance,
                p.policy.log_std_init,
            )
            files = (snake_params, *snake_files.files)
            loaded.append(dataclasses.replace(snake_files, files=files))
    except FileProblem as err:
        raise fail(str(err)) from None
    try:
        table = rows([arm for t in loaded for arm in t.arms])
    except ValueError as err:
        raise fail(str(err)) from None
    page = render_markdown(
        table,
        correlations(table),
        {t.task: [str(f) for f in t.files] for t in loaded},
        {t.task: t.commits for t in loaded},
        "repro ranking-vs-rl",
        os.path.relpath(figure, out.parent),
        {t.task: t.walking for t in loaded if t.walking is not None},
    )
    png = render_figure(table)
    atomic_write_text(out, page)
    atomic_write(figure, lambda handle: handle.write(png))
    typer.echo(f"{len(table)} arms of {len(loaded)} tasks -> {out}, {figure}")


def register(app: typer.Typer) -> None:
    app.command("ranking-vs-rl")(ranking_vs_rl)
