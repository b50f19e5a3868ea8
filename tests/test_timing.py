"""The wall-time bounds of a pipeline run (snake_trex.pipeline.timing) and timing.json."""

from __future__ import annotations

import itertools
import json
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from snake_trex.pipeline.parallel import StageRun, write_timing
from snake_trex.pipeline.timing import (
    critical_path,
    empty_slots_by_company,
    lower_bound,
    speedup_needed,
    stage_kind,
)

# the pipeline's shape in small: one upstream stage, then independent ones, then a report
GRAPH = {
    "demonstrate": set(),
    "policy@a": {"demonstrate"},
    "policy@b": {"demonstrate"},
    "policy@c": {"demonstrate"},
    "control@x": set(),
    "report": {"policy@a", "policy@b", "policy@c", "control@x"},
}
SECONDS = {
    "demonstrate": 10.0,
    "policy@a": 5.0,
    "policy@b": 5.0,
    "policy@c": 5.0,
    "control@x": 5.0,
    "report": 1.0,
}


def test_critical_path_and_bound_of_a_known_graph() -> None:
    length, chain = critical_path(GRAPH, SECONDS)
    assert length == 16.0 and chain == ["demonstrate", "policy@a", "report"]
    assert lower_bound(GRAPH, SECONDS, jobs=1) == 31.0
    assert lower_bound(GRAPH, SECONDS, jobs=2) == 16.0  # the path, not 31 / 2
    with pytest.raises(ValueError, match="jobs"):
        lower_bound(GRAPH, SECONDS, jobs=0)
    assert stage_kind("policy@pair-0") == "policy" and stage_kind("ranking") == "ranking"


def test_speedup_needed() -> None:
    ppo = ["demonstrate", "policy@a", "policy@b", "policy@c", "control@x"]
    assert speedup_needed(GRAPH, SECONDS, 2, 16.0, ppo) == 1.0
    factor = speedup_needed(GRAPH, SECONDS, 2, 8.0, ppo)
    assert factor is not None and factor == pytest.approx(15 / 7, rel=1e-6)  # (10 + 5) / f + 1 = 8
    assert speedup_needed(GRAPH, SECONDS, 2, 0.5, ppo) is None  # 'report' alone takes 1 s


@st.composite
def graphs(draw):  # type: ignore[no-untyped-def]
    n = draw(st.integers(1, 8))
    names = [f"s{i}" for i in range(n)]
    upstream = {
        name: set(draw(st.lists(st.sampled_from(names[:i]), max_size=i))) if i else set()
        for i, name in enumerate(names)
    }
    seconds = {name: draw(st.floats(0, 100)) for name in names}
    return upstream, seconds


@given(graphs(), st.integers(1, 4))
def test_bound_properties(graph, jobs: int) -> None:  # type: ignore[no-untyped-def]
    upstream, seconds = graph
    length, chain = critical_path(upstream, seconds)
    # the chain is a chain of dependencies and its length is its stages' sum
    assert all(a in upstream[b] for a, b in itertools.pairwise(chain))
    assert length == pytest.approx(sum(seconds[s] for s in chain))
    bound = lower_bound(upstream, seconds, jobs)
    assert bound >= max(seconds.values()) - 1e-9
    assert bound >= sum(seconds.values()) / jobs - 1e-9
    assert lower_bound(upstream, seconds, jobs + 1) <= bound + 1e-9


def test_timing_json_has_offsets_and_load(tmp_path: Path) -> None:
    runs = [StageRun("a", 100.0, 103.0, 0), StageRun("b", 101.5, 104.0, 1)]
    path = tmp_path / "timing.json"
    write_timing(path, runs, 2, 4.0, began=100.0, load_average=(0.1234, 0.5, 1.0))
    payload = json.loads(path.read_text())
    assert payload["load_average_at_start"] == [0.12, 0.5, 1.0]
    assert payload["stages"][1] == {
        "stage": "b",
        "seconds": 2.5,
        "returncode": 1,
        "start_s": 1.5,
        "end_s": 4.0,
    }
    write_timing(path, runs, 2, 4.0)  # without a start: durations only
    assert "start_s" not in json.loads(path.read_text())["stages"][0]


def _run(stage: str, start: float, end: float) -> dict:
    return {"stage": stage, "seconds": end - start, "start_s": start, "end_s": end}


def test_empty_slots_are_booked_to_what_ran_meanwhile() -> None:
    stages = [
        _run("control@a", 0.0, 4.0),
        _run("demonstrate", 0.0, 10.0),
        _run("rollout", 10.0, 12.0),
        _run("policy@a", 12.0, 20.0),
        _run("policy@b", 12.0, 17.0),
    ]
    empty = empty_slots_by_company(stages, jobs=2, wall=21.0)
    assert empty == pytest.approx(
        {"demonstrate": 6.0, "rollout": 2.0, "policy": 3.0, "nothing": 2.0}
    )


@given(
    st.lists(
        st.tuples(st.floats(0, 100, allow_nan=False), st.floats(0.1, 50, allow_nan=False)),
        min_size=1,
        max_size=8,
    ),
    st.integers(1, 4),
)
def test_empty_slots_add_up_to_jobs_times_wall_minus_work(spans, jobs) -> None:
    # a schedule never runs more than `jobs` stages at once: pack the spans into lanes
    lanes = [0.0] * jobs
    stages = []
    for i, (gap, length) in enumerate(spans):
        lane = min(range(jobs), key=lanes.__getitem__)
        start = lanes[lane] + gap
        stages.append(_run(f"policy@{i}", start, start + length))
        lanes[lane] = start + length
    wall = max(lanes) + 1.0
    work = sum(s["seconds"] for s in stages)
    empty = empty_slots_by_company(stages, jobs, wall)
    assert sum(empty.values()) == pytest.approx(jobs * wall - work, rel=1e-9, abs=1e-6)
    assert all(v > 0 for v in empty.values())


def test_parts_of_a_resumed_run_merge_into_one() -> None:
    from snake_trex.pipeline.timing import merged_parts

    first = {
        "wall_time_s": 100.0,
        "stages": [
            {"stage": "a", "seconds": 40.0, "returncode": 0},
            {"stage": "b", "seconds": 60.0, "returncode": 143},  # the part's end stopped it
        ],
    }
    second = {
        "wall_time_s": 90.0,
        "stages": [
            {"stage": "a", "seconds": 1.2, "returncode": 0},  # restored from the run-cache
            {"stage": "b", "seconds": 80.0, "returncode": 0},
            {"stage": "c", "seconds": 5.0, "returncode": 2},  # failed: no record of it
        ],
    }
    seconds, wall, lost = merged_parts([first, second])
    assert seconds == {"a": 40.0, "b": 80.0} and wall == 190.0 and lost == 65.0
    assert merged_parts([second, first])[0] == seconds  # the parts' order does not matter
    with pytest.raises(ValueError, match="no timing parts"):
        merged_parts([])
