"""Run the DVC pipeline's independent stages in parallel (README "Using both cores").

``dvc repro`` runs one stage at a time. DVC releases its repository lock while a
stage's command runs, so independent stages can be reproduced by separate
``dvc --wait-for-lock repro --single-item <stage>`` processes. :func:`schedule` walks the
stage graph in dependency order and keeps up to ``jobs`` such processes busy; a stage
starts only when every stage it depends on has finished. Nothing is reimplemented from
DVC: each process is an ordinary ``dvc repro`` of one stage, so caching, ``dvc.lock``
and the run-cache behave as in a serial run, and a serial ``dvc repro`` afterwards
finds nothing to do.
"""

from __future__ import annotations

import json
import logging
import subprocess
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StageRun:
    stage: str
    start: float
    end: float
    returncode: int

    @property
    def seconds(self) -> float:
        return self.end - self.start


def stage_graph(root: Path) -> dict[str, set[str]]:
    """Stage name -> names of the stages it depends on, from DVC's own graph."""
    from dvc.repo import Repo

    with Repo(str(root)) as repo:
        graph = repo.index.graph
        return {
            stage.addressing: {up.addressing for up in graph.successors(stage)}
            for stage in graph.nodes
        }


def topological_order(upstream: Mapping[str, set[str]]) -> list[str]:
    """Stages in an order where each comes after everything it depends on (stable by name)."""
    done: list[str] = []
    remaining = dict(upstream)
    while remaining:
        ready = sorted(s for s, ups in remaining.items() if ups <= set(done))
        if not ready:
            raise ValueError(f"cycle or unknown dependency among {sorted(remaining)}")
        done.extend(ready)
        for s in ready:
            del remaining[s]
    return done


def schedule(
    upstream: Mapping[str, set[str]],
    launch: Callable[[str], subprocess.Popen],
    jobs: int,
    poll_interval: float = 0.2,
) -> list[StageRun]:
    """Run every stage once its upstream stages are done, at most ``jobs`` at a time.

    ``launch(stage)`` starts the stage's process. After a failure no new stage starts;
    running ones finish. Returns the runs in order of completion.
    """
    if jobs < 1:
        raise ValueError(f"jobs: must be >= 1, got {jobs}")
    order = topological_order(upstream)
    pending = list(order)
    running: dict[str, tuple[subprocess.Popen, float]] = {}
    finished: dict[str, StageRun] = {}
    failed = False
    while pending or running:
        if not failed:
            for stage in list(pending):
                if len(running) >= jobs:
                    break
                if all(u in finished for u in upstream[stage]):
                    pending.remove(stage)
                    log.info("start %s", stage)
                    running[stage] = (launch(stage), time.time())
        if failed and not running:
            break
        time.sleep(poll_interval)
        for stage, (proc, start) in list(running.items()):
            rc = proc.poll()
            if rc is None:
                continue
            del running[stage]
            finished[stage] = StageRun(stage, start, time.time(), rc)
            log.info("done  %s (%.0f s, exit %d)", stage, finished[stage].seconds, rc)
            failed |= rc != 0
    return list(finished.values())


def dvc_launcher(root: Path, dvc: Sequence[str] = ("dvc",), log_dir: Path | None = None):  # type: ignore[no-untyped-def]
    """A ``launch`` for :func:`schedule`: one ``dvc repro --single-item`` per stage."""

    def launch(stage: str) -> subprocess.Popen:
        out = subprocess.DEVNULL
        if log_dir is not None:
            log_dir.mkdir(parents=True, exist_ok=True)
            out = open(log_dir / f"{stage.replace('@', '_')}.log", "w")  # noqa: SIM115
        return subprocess.Popen(
            [*dvc, "--wait-for-lock", "repro", "--single-item", stage],
            cwd=root,
            stdout=out,
            stderr=subprocess.STDOUT,
        )

    return launch


def write_timing(path: Path, runs: Sequence[StageRun], jobs: int, wall: float) -> None:
    """Per-stage wall times of a run, as JSON (the README's timing table reads it)."""
    from snake_trex.io import atomic_write_text
    from snake_trex.pipeline.provenance import cpu_model

    payload = {
        "jobs": jobs,
        "wall_time_s": round(wall, 1),
        "cpu_model": cpu_model(),
        "stages": [
            {"stage": r.stage, "seconds": round(r.seconds, 1), "returncode": r.returncode}
            for r in runs
        ],
    }
    atomic_write_text(path, json.dumps(payload, indent=2) + "\n")
