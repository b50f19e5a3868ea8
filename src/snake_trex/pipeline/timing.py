"""What a pipeline run's wall time is made of (docs/pipeline.md "Where the time goes").

Pure functions over a run's per-stage durations (``repro/timing.json``) and DVC's stage
graph (stage -> the stages it depends on). No schedule on ``jobs`` cores can finish
before the longer of two bounds: the critical path (the longest chain of dependent
stages, by duration) and the total work divided by ``jobs``.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from snake_trex.pipeline.parallel import topological_order


def critical_path(
    upstream: Mapping[str, set[str]], seconds: Mapping[str, float]
) -> tuple[float, list[str]]:
    """Length and stages of the longest dependent chain; stages without a time count 0."""
    finish: dict[str, float] = {}
    before: dict[str, str | None] = {}
    for stage in topological_order(upstream):
        last = max(sorted(upstream[stage]), key=finish.__getitem__, default=None)  # ties: by name
        finish[stage] = seconds.get(stage, 0.0) + (finish[last] if last is not None else 0.0)
        before[stage] = last
    if not finish:
        return 0.0, []
    end: str | None = max(finish, key=finish.__getitem__)
    length = finish[end]  # type: ignore[index]
    chain: list[str] = []
    while end is not None:
        chain.append(end)
        end = before[end]
    return length, chain[::-1]


def lower_bound(upstream: Mapping[str, set[str]], seconds: Mapping[str, float], jobs: int) -> float:
    """max(critical path, work / jobs): the least wall time of any schedule on ``jobs`` cores."""
    if jobs < 1:
        raise ValueError(f"jobs: must be >= 1, got {jobs}")
    work = sum(seconds.get(s, 0.0) for s in upstream)
    return max(critical_path(upstream, seconds)[0], work / jobs)


def speedup_needed(
    upstream: Mapping[str, set[str]],
    seconds: Mapping[str, float],
    jobs: int,
    target: float,
    faster: Iterable[str],
) -> float | None:
    """Least factor by which the ``faster`` stages must speed up for the bound to reach ``target``.

    1.0 when the bound already meets it; None when even infinitely fast ``faster``
    stages leave the bound above ``target``.
    """
    chosen = set(faster)

    def bound(factor: float) -> float:
        scaled = {s: t / factor if s in chosen else t for s, t in seconds.items()}
        return lower_bound(upstream, scaled, jobs)

    if bound(1.0) <= target:
        return 1.0
    if bound(float("inf")) > target:
        return None
    low, high = 1.0, 2.0
    while bound(high) > target:
        low, high = high, high * 2
    for _ in range(60):
        mid = (low + high) / 2
        low, high = (mid, high) if bound(mid) > target else (low, mid)
    return high


def stage_kind(stage: str) -> str:
    """``policy@pair-0`` -> ``policy``: the stage's name in dvc.yaml, without its matrix item."""
    return stage.split("@", 1)[0]


def empty_slots_by_company(
    stages: Sequence[Mapping[str, Any]], jobs: int, wall: float
) -> dict[str, float]:
    """Empty stage-slot seconds, keyed by the kinds of the stages that ran meanwhile.

    Sweeps the ``start_s``/``end_s`` offsets of ``timing.json``: in every interval with
    fewer than ``jobs`` stages running, ``(jobs - running) * length`` slot-seconds are
    empty, booked to the sorted kinds of the running stages ("nothing" when none ran:
    the scheduler's own gaps). A slot is an idle core unless a running stage keeps a
    second core busy itself (worker threads or processes).
    """
    edges = sorted({0.0, wall, *(s["start_s"] for s in stages), *(s["end_s"] for s in stages)})
    empty: dict[str, float] = defaultdict(float)
    for lo, hi in itertools.pairwise(edges):
        mid = (lo + hi) / 2
        running = [s for s in stages if s["start_s"] <= mid < s["end_s"]]
        if len(running) < jobs:
            company = " + ".join(sorted(stage_kind(s["stage"]) for s in running)) or "nothing"
            empty[company] += (jobs - len(running)) * (hi - lo)
    return dict(empty)


def merged_parts(
    parts: Sequence[Mapping[str, Any]],
) -> tuple[dict[str, float], float, float]:
    """One run made of several ``repro run-pipeline`` parts (a long pipeline resumed from
    the run-cache, one part per session): per stage the seconds of the part that ran it,
    the parts' wall times summed, and the seconds lost to stages that did not finish.

    A stage's record is its longest one with return code 0 (a later part restores a
    finished stage in about a second); a record with another return code (a stage the
    end of a part interrupted, or one that failed) counts as lost. A stage no part
    finished is left out. ValueError if there are no parts.
    """
    if not parts:
        raise ValueError("no timing parts")
    seconds: dict[str, float] = {}
    lost = 0.0
    for part in parts:
        for record in part["stages"]:
            t = float(record["seconds"])
            if record.get("returncode", 0) != 0:
                lost += t
            elif t > seconds.get(record["stage"], -1.0):
                seconds[record["stage"]] = t
    wall = sum(float(part["wall_time_s"]) for part in parts)
    return seconds, wall, lost
