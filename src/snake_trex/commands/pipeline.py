"""``repro run-pipeline``: ``dvc repro`` with independent stages on several cores."""

from __future__ import annotations

import contextlib
import logging
import os
import shutil
import signal
import sys
import time
from pathlib import Path

import typer

from snake_trex.commands._common import fail, setup_logging

log = logging.getLogger(__name__)

INTERRUPTS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)
"""The signals that stop a run (Ctrl-C, ``kill`` / ``timeout``, a closed terminal)."""


def run_pipeline(
    jobs: int = typer.Option(2, "--jobs", "-j", min=1, help="Stages to run at once (cores)."),
    root: Path = typer.Option(
        Path("."), exists=True, file_okay=False, help="Repository root (holds dvc.yaml)."
    ),
    timing: Path = typer.Option(Path("repro/timing.json"), help="Per-stage wall times."),
    logs: Path = typer.Option(Path("repro/logs"), help="One log file per stage."),
    stages: list[str] = typer.Option(
        [],
        "--stage",
        "-s",
        help="Only this stage and what it depends on (a name, a matrix stage's base name or "
        "a shell pattern such as '*_swimmer*'); repeatable. Default: every stage.",
    ),
) -> None:
    """Reproduce every DVC stage, up to --jobs at a time.

    Each stage runs as its own `dvc repro --single-item` process, started as soon as the
    stages it depends on are done, so dvc.lock, the cache and the run-cache are DVC's own;
    progress goes to the terminal, each stage's output to --logs, wall times to --timing.
    One `dvc status` first: the stages it finds up to date, with everything upstream of
    them, are not started at all. On Ctrl-C / SIGTERM / SIGHUP (a closed
    terminal) the signal is passed to the running stages, they are awaited, and a rerun
    resumes where it stopped. With --stage, only the chosen stages and the stages upstream
    of them run (one task of the calibration, say).
    Exit codes: 0 done, 2 a stage failed or bad input, 128 + the signal (129 SIGHUP,
    130 SIGINT, 143 SIGTERM) interrupted.
    """
    setup_logging()
    run_stages(root, jobs, timing, logs, stages)


def run_stages(root: Path, jobs: int, timing: Path, logs: Path, stages: list[str]) -> None:
    """What ``repro run-pipeline`` does (``timing`` and ``logs`` relative to ``root``);
    raises typer.Exit with its exit code where it does not end in 0."""
    from snake_trex.pipeline.parallel import (
        Stop,
        changed_stages,
        dvc_launcher,
        schedule,
        select_upstream,
        stage_graph,
        still_to_run,
        write_timing,
    )

    if not (root / "dvc.yaml").is_file():
        raise fail(f"--root: {root} holds no dvc.yaml")
    graph = stage_graph(root)
    if stages:
        try:
            graph = select_upstream(graph, stages)
        except ValueError as err:
            raise fail(f"--stage: {err} in {root / 'dvc.yaml'}") from None
    start = time.time()
    load = os.getloadavg()
    selected = len(graph)
    graph = still_to_run(graph, changed_stages(root))
    up_to_date = selected - len(graph)
    log.info("%d of %d stages up to date (dvc status): not started", up_to_date, selected)
    dvc = shutil.which("dvc") or str(Path(sys.executable).with_name("dvc"))
    stop = Stop()
    previous = {s: signal.signal(s, lambda n, _f: stop.set(n)) for s in INTERRUPTS}
    try:
        runs = schedule(graph, dvc_launcher(root, (dvc,), root / logs), jobs, stop=stop)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
    write_timing(
        root / timing,
        runs,
        jobs,
        time.time() - start,
        interrupted=stop.is_set(),
        began=start,
        load_average=load,
        up_to_date=up_to_date,
    )
    if stop.is_set():
        stopped = [r.stage for r in runs if r.returncode != 0]
        # after SIGHUP the terminal may be gone: the message is lost, the exit code is not
        with contextlib.suppress(OSError):
            typer.echo(
                f"interrupted ({stop.signum.name}) after {time.time() - start:.0f} s: stopped "
                f"{', '.join(stopped) or 'no running stage'}; "
                f"{sum(r.returncode == 0 for r in runs)} stages finished and are kept. "
                "Run the same command again to resume.",
                err=True,
            )
        raise typer.Exit(128 + int(stop.signum))
    bad = [r.stage for r in runs if r.returncode != 0]
    if bad:
        raise fail(f"stage(s) failed: {', '.join(bad)}; see {root / logs}")
    typer.echo(
        f"{len(runs)} stages in {time.time() - start:.0f} s with {jobs} jobs "
        f"({up_to_date} up to date, not started)"
    )


def register(app: typer.Typer) -> None:
    app.command("run-pipeline")(run_pipeline)
