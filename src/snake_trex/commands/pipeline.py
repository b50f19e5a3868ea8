"""``repro run-pipeline``: ``dvc repro`` with independent stages on several cores."""

from __future__ import annotations

import shutil
import sys
import time
from pathlib import Path

import typer

from snake_trex.commands._common import fail, setup_logging


def run_pipeline(
    jobs: int = typer.Option(2, "--jobs", "-j", help="Stages to run at once (cores)."),
    root: Path = typer.Option(Path("."), help="Repository root (holds dvc.yaml)."),
    timing: Path = typer.Option(Path("repro/timing.json"), help="Per-stage wall times."),
    logs: Path = typer.Option(Path("repro/logs"), help="One log file per stage."),
) -> None:
    """Reproduce every DVC stage, up to --jobs at a time, then verify with `dvc repro`."""
    setup_logging()
    from snake_trex.pipeline.parallel import dvc_launcher, schedule, stage_graph, write_timing

    dvc = shutil.which("dvc") or str(Path(sys.executable).with_name("dvc"))
    start = time.time()
    runs = schedule(stage_graph(root), dvc_launcher(root, (dvc,), root / logs), jobs)
    write_timing(root / timing, runs, jobs, time.time() - start)
    bad = [r.stage for r in runs if r.returncode != 0]
    if bad:
        raise fail(f"stage(s) failed: {', '.join(bad)}; see {root / logs}")
    typer.echo(f"{len(runs)} stages in {time.time() - start:.0f} s with {jobs} jobs")


def register(app: typer.Typer) -> None:
    app.command("run-pipeline")(run_pipeline)
