"""Run the DVC pipeline's independent stages in parallel (docs/pipeline.md "Using both cores").

``dvc repro`` runs one stage at a time. DVC releases its repository lock while a
stage's command runs, so independent stages can be reproduced by separate
``dvc --wait-for-lock repro --single-item <stage>`` processes. :func:`schedule` walks the
stage graph in dependency order and keeps up to ``jobs`` such processes busy; a stage
starts only when every stage it depends on has finished. Nothing is reimplemented from
DVC: each process is an ordinary ``dvc repro`` of one stage, so caching, ``dvc.lock``
and the run-cache behave as in a serial run, and a serial ``dvc repro`` afterwards
finds nothing to do.

Interrupts: when ``stop`` is set (``run-pipeline`` sets it on SIGINT, SIGTERM and SIGHUP),
no new stage starts and the signal is forwarded to every running stage's process group
(``dvc`` and the stage command under it); the scheduler waits for them to exit, so no
process is left running and DVC, which commits a stage only when its command finished,
stays consistent: the next run resumes with the unfinished stages.
"""

from __future__ import annotations

import contextlib
import fnmatch
import json
import logging
import os
import signal
import subprocess
import threading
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
    """Stage name -> names of the stages it depends on, from DVC's own graph: the stages of
    ``root/dvc.yaml`` only (a repository may hold more pipelines, e.g. calibration/)."""
    from dvc.repo import Repo

    own = (Path(root) / "dvc.yaml").resolve()
    # Stage addresses are relative to the working directory: read them from the root,
    # where the stage processes run.
    with contextlib.chdir(root), Repo(".") as repo:
        graph = repo.index.graph
        mine = [s for s in graph.nodes if Path(s.path).resolve() == own]
        return {
            stage.addressing: {up.addressing for up in graph.successors(stage)} for stage in mine
        }


def changed_stages(root: Path) -> set[str]:
    """The stages of ``root/dvc.yaml`` that ``dvc status`` reports (a dep, a param or an
    output differing from ``dvc.lock``, an output missing from the cache, an
    ``always_changed`` stage): one status for the whole pipeline, where a ``dvc repro`` of
    each stage would parse the pipeline and ask again. Where another DVC process holds a
    stage's outputs (a second run in the same clone), every stage counts as changed, and
    each stage's own ``dvc --wait-for-lock repro`` decides, as without this status."""
    from dvc.lock import LockError
    from dvc.repo import Repo

    with contextlib.chdir(root), Repo(".") as repo:
        try:
            return set(repo.status(targets=["dvc.yaml"]))
        except LockError as err:
            log.warning("dvc status: %s; every stage goes to dvc repro", str(err).splitlines()[0])
            return {stage.addressing for stage in repo.index.stages}


def still_to_run(upstream: Mapping[str, set[str]], changed: set[str]) -> dict[str, set[str]]:
    """The part of the stage graph a run passes to ``dvc repro``: every changed stage and
    every stage downstream of one (a dep it reads may change when the changed one runs).
    The others are up to date, and so is everything upstream of them: no ``dvc repro``
    would run them, so they are not started. Edges to them are dropped (they are done)."""
    stale: set[str] = set()
    for stage in topological_order(upstream):
        if stage in changed or upstream[stage] & stale:
            stale.add(stage)
    return {s: upstream[s] & stale for s in upstream if s in stale}


def select_upstream(
    upstream: Mapping[str, set[str]], patterns: Sequence[str]
) -> dict[str, set[str]]:
    """The part of the stage graph a run of ``patterns`` needs: every stage whose name
    matches one of the shell-style patterns (``policy_*_swimmer@*``, or a matrix stage's
    base name, which stands for each of its items), and every stage upstream of one.

    Raises ``ValueError`` naming a pattern that matches no stage.
    """
    chosen: set[str] = set()
    for pattern in patterns:
        hits = {
            s for s in upstream if fnmatch.fnmatchcase(s, pattern) or s.split("@")[0] == pattern
        }
        if not hits:
            raise ValueError(f"{pattern!r} matches no stage")
        chosen |= hits
    todo = list(chosen)
    while todo:
        for up in upstream[todo.pop()]:
            if up not in chosen:
                chosen.add(up)
                todo.append(up)
    return {s: set(upstream[s]) for s in upstream if s in chosen}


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


def critical_path_order(upstream: Mapping[str, set[str]]) -> list[str]:
    """:func:`topological_order`, with the stages that head the longest chain of stages
    still to come first: a scheduler that starts ready stages in this order starts the
    demonstrator before a control that nothing long waits for."""
    order = topological_order(upstream)
    height = dict.fromkeys(order, 1)
    for stage in reversed(order):  # every downstream stage comes later in ``order``
        for u in upstream[stage]:
            height[u] = max(height[u], height[stage] + 1)
    index = {s: i for i, s in enumerate(order)}
    return sorted(order, key=lambda s: (-height[s], index[s]))


class Stop:
    """Set by a signal handler: which signal asked the scheduler to stop."""

    def __init__(self) -> None:
        self.event = threading.Event()
        self.signum = signal.SIGINT

    def set(self, signum: int) -> None:
        self.signum = signal.Signals(signum)
        self.event.set()

    def is_set(self) -> bool:
        return self.event.is_set()


def schedule(
    upstream: Mapping[str, set[str]],
    launch: Callable[[str], subprocess.Popen],
    jobs: int,
    poll_interval: float = 0.2,
    stop: Stop | None = None,
) -> list[StageRun]:
    """Run every stage once its upstream stages are done, at most ``jobs`` at a time,
    ready stages in :func:`critical_path_order`.

    ``launch(stage)`` starts the stage's process (in its own process group). After a
    failure no new stage starts; running ones finish. When ``stop`` is set, the signal is
    forwarded to the running stages and the scheduler waits for them. Progress (done,
    running, left, elapsed) is logged at every start and end. Returns the runs in order
    of completion; an interrupted stage has a negative return code.
    """
    if jobs < 1:
        raise ValueError(f"jobs: must be >= 1, got {jobs}")
    pending = critical_path_order(upstream)
    running: dict[str, tuple[subprocess.Popen, float]] = {}
    finished: dict[str, StageRun] = {}
    failed = forwarded = False
    began = time.time()

    def progress(what: str, stage: str) -> None:
        log.info(
            "%s %s  [%d done, %d running, %d left, %.0f s]",
            what,
            stage,
            len(finished),
            len(running),
            len(pending),
            time.time() - began,
        )

    while pending or running:
        stopping = stop is not None and stop.is_set()
        if stopping and not forwarded:
            for proc, _ in running.values():
                _signal_group(proc, stop.signum)  # type: ignore[union-attr]
            forwarded = True
        if not failed and not stopping:
            for stage in list(pending):
                if len(running) >= jobs:
                    break
                if all(u in finished for u in upstream[stage]):
                    pending.remove(stage)
                    running[stage] = (launch(stage), time.time())
                    progress("start", stage)
        if (failed or stopping) and not running:
            break
        time.sleep(poll_interval)
        for stage, (proc, start) in list(running.items()):
            rc = proc.poll()
            if rc is None:
                continue
            del running[stage]
            finished[stage] = StageRun(stage, start, time.time(), rc)
            progress(f"done (exit {rc}, {finished[stage].seconds:.0f} s)", stage)
            failed |= rc != 0 and not stopping
    return list(finished.values())


def _signal_group(proc: subprocess.Popen, signum: int) -> None:
    with contextlib.suppress(ProcessLookupError):  # it has just exited
        os.killpg(proc.pid, signum)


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
            start_new_session=True,  # signals reach it only through the scheduler
        )

    return launch


def write_timing(
    path: Path,
    runs: Sequence[StageRun],
    jobs: int,
    wall: float,
    interrupted: bool = False,
    began: float | None = None,
    load_average: tuple[float, float, float] | None = None,
    up_to_date: int | None = None,
) -> None:
    """Per-stage wall times of a run, as JSON (docs/pipeline.md reads it).

    With ``began`` (the run's ``time.time()`` at its start) each stage also gets its
    start and end in seconds since then, so the schedule can be drawn and its idle core
    time counted (``benchmarks/schedule_bound.py``). ``load_average`` is the machine's
    1/5/15-minute load when the run started: how quiet it was. ``up_to_date`` counts the
    stages found up to date and not started (:func:`still_to_run`; they have no entry).
    """
    from snake_trex.io import atomic_write_text
    from snake_trex.pipeline.provenance import cpu_model

    def entry(r: StageRun) -> dict:
        out = {"stage": r.stage, "seconds": round(r.seconds, 1), "returncode": r.returncode}
        if began is not None:
            out["start_s"] = round(r.start - began, 1)
            out["end_s"] = round(r.end - began, 1)
        return out

    payload = {
        "jobs": jobs,
        "wall_time_s": round(wall, 1),
        "interrupted": interrupted,
        "cpu_model": cpu_model(),
        "cpu_count": os.cpu_count(),
        "stages": [entry(r) for r in runs],
    }
    if load_average is not None:
        payload["load_average_at_start"] = [round(x, 2) for x in load_average]
    if up_to_date is not None:
        payload["up_to_date"] = up_to_date
    atomic_write_text(path, json.dumps(payload, indent=2) + "\n")
