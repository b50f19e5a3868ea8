"""The parallel stage runner: dependency order, the jobs limit, and clean interrupts."""

from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from typer.testing import CliRunner

from conftest import ROOT
from snake_trex.cli import app
from snake_trex.pipeline.parallel import (
    Stop,
    critical_path_order,
    schedule,
    select_upstream,
    still_to_run,
    topological_order,
)

GRAPH = {"a": set(), "b": {"a"}, "c": {"a"}, "d": {"b", "c"}}


def _sleeper(seconds: float, log: list[str]):  # type: ignore[no-untyped-def]
    def launch(stage: str) -> subprocess.Popen:
        log.append(stage)
        return subprocess.Popen(
            [sys.executable, "-c", f"import time; time.sleep({seconds})"], start_new_session=True
        )

    return launch


def test_schedule_respects_dependencies_and_jobs() -> None:
    assert topological_order(GRAPH) == ["a", "b", "c", "d"]
    started: list[str] = []
    runs = schedule(GRAPH, _sleeper(0.3, started), jobs=2, poll_interval=0.05)
    by = {r.stage: r for r in runs}
    assert set(by) == set(GRAPH) and all(r.returncode == 0 for r in runs)
    assert by["b"].start >= by["a"].end and by["d"].start >= max(by["b"].end, by["c"].end)
    # b and c ran at the same time (2 jobs)
    assert by["c"].start < by["b"].end and by["b"].start < by["c"].end
    with pytest.raises(ValueError, match="jobs"):
        schedule(GRAPH, _sleeper(0, []), jobs=0)


def test_selected_stages_bring_everything_upstream_and_nothing_else() -> None:
    graph = {
        "demonstrate_swimmer": set(), "rollout_swimmer": {"demonstrate_swimmer"},
        "policy_swimmer@0": {"rollout_swimmer"}, "policy_swimmer@1": {"rollout_swimmer"},
        "demonstrate_hopper": set(), "report": {"policy_swimmer@0", "demonstrate_hopper"},
    }  # fmt: skip
    swimmer = {"demonstrate_swimmer", "rollout_swimmer", "policy_swimmer@0", "policy_swimmer@1"}
    assert set(select_upstream(graph, ["*_swimmer*"])) == swimmer
    assert set(select_upstream(graph, ["policy_swimmer"])) == swimmer  # a matrix's base name
    assert set(select_upstream(graph, ["policy_swimmer@1"])) == swimmer - {"policy_swimmer@0"}
    assert select_upstream(graph, ["report"]) == {
        s: ups for s, ups in graph.items() if s != "policy_swimmer@1"
    }
    with pytest.raises(ValueError, match="'nothing_\\*' matches no stage"):
        select_upstream(graph, ["*_swimmer", "nothing_*"])


def test_what_is_still_to_run_is_every_changed_stage_and_everything_downstream() -> None:
    # a -> b, a -> c, b and c -> d: b changed; a and c are done, d reads what b writes
    assert still_to_run(GRAPH, {"b"}) == {"b": set(), "d": {"b"}}
    assert still_to_run(GRAPH, {"a"}) == GRAPH
    assert still_to_run(GRAPH, set()) == {}
    assert still_to_run(GRAPH, {"d", "not-in-the-graph"}) == {"d": set()}


@st.composite
def _dags(draw: st.DrawFn) -> dict[str, set[str]]:
    """A stage graph: stage i may depend on any stage before it."""
    n = draw(st.integers(1, 12))
    return {
        f"s{i}": {f"s{j}" for j in draw(st.sets(st.integers(0, i - 1)))} if i else set()
        for i in range(n)
    }


@given(data=st.data())
def test_a_stage_left_out_has_no_changed_stage_at_or_above_it(data: st.DataObject) -> None:
    graph = data.draw(_dags())
    changed = data.draw(st.sets(st.sampled_from(sorted(graph))))
    run = still_to_run(graph, changed)

    def above(stage: str) -> set[str]:
        seen, todo = {stage}, [stage]
        while todo:
            for up in graph[todo.pop()]:
                if up not in seen:
                    seen.add(up)
                    todo.append(up)
        return seen

    for stage in graph:
        assert (stage in run) == bool(above(stage) & changed), stage
    for stage, ups in run.items():
        assert ups == graph[stage] & set(run)  # the edges among the stages to run, kept
    assert sorted(topological_order(run)) == sorted(run)  # a graph schedule() can walk


def test_ready_stages_start_by_the_longest_chain_behind_them() -> None:
    # the study pipeline's shape: controls sort before the demonstrator by name, but the
    # demonstrator heads the long chain (roll-out, reward net, agent, summary)
    graph = {
        "control-0": set(), "control-1": set(), "demonstrate": set(),
        "rollout": {"demonstrate"}, "reward_net": {"rollout"}, "policy": {"reward_net"},
        "summary": {"policy", "control-0", "control-1"},
    }  # fmt: skip
    order = critical_path_order(graph)
    assert order[0] == "demonstrate"
    assert all(order.index(u) < order.index(s) for s, ups in graph.items() for u in ups)
    started: list[str] = []
    schedule(graph, _sleeper(0.05, started), jobs=2, poll_interval=0.01)
    assert started[:2] == ["demonstrate", "control-0"]


def test_stop_forwards_the_signal_and_waits() -> None:
    started: list[str] = []
    stop = Stop()
    threading.Timer(0.5, stop.set, args=(signal.SIGTERM,)).start()
    t0 = time.time()
    runs = schedule(GRAPH, _sleeper(30, started), jobs=2, poll_interval=0.05, stop=stop)
    assert time.time() - t0 < 20  # the 30 s children were stopped, not awaited to the end
    assert started == ["a"] and [r.stage for r in runs] == ["a"]
    assert runs[0].returncode == -signal.SIGTERM


QUICK = """\
import os
from pathlib import Path

with open("quick_runs", "a") as runs:  # one character per run of the stage
    runs.write(".")
Path("quick.txt").write_text("y")
Path("quick_group").write_text(str(os.getpgid(0)))  # the stage's process group
"""

SLOW = """\
import os
import time
from pathlib import Path

Path("started.tmp").write_text(str(os.getpgid(0)))  # the stage's process group
os.replace("started.tmp", "started")
end = time.time() + 60
while Path("hold").exists() and time.time() < end:  # held until the test lets it go
    time.sleep(0.05)
Path("slow.txt").write_text("x")
"""


@pytest.fixture(scope="module")
def dvc_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A ``.dvc`` directory of ``dvc init --no-scm``, made once (the command takes seconds)."""
    root = tmp_path_factory.mktemp("dvc-init")
    subprocess.run(["dvc", "init", "--no-scm", "-q"], cwd=root, check=True)
    return root / ".dvc"


def _tiny_repo(root: Path, dvc_dir: Path) -> None:
    """Two independent stages: 'quick', and 'slow', which waits while ``hold`` exists."""
    shutil.copytree(dvc_dir, root / ".dvc")
    (root / "quick.py").write_text(QUICK)
    (root / "slow.py").write_text(SLOW)
    (root / "dvc.yaml").write_text(
        "stages:\n"
        "  quick:\n"
        "    cmd: python quick.py\n"
        "    outs: [quick.txt]\n"
        "  slow:\n"
        "    cmd: python slow.py\n"
        "    outs: [slow.txt]\n"
    )


def _running_in_group(group: int) -> list[str]:
    """The processes of process group ``group`` that still run (not zombies)."""
    ps = subprocess.run(["ps", "-eo", "pgid=,stat=,args="], capture_output=True, text=True)
    rows = [line.split(None, 2) for line in ps.stdout.splitlines()]
    return [" ".join(r) for r in rows if int(r[0]) == group and not r[1].startswith("Z")]


def _group_of(marker: Path, proc: subprocess.Popen, deadline: float) -> int:
    """The process group a stage wrote to ``marker``, once it has (``run-pipeline`` runs)."""
    while not marker.exists() and proc.poll() is None and time.time() < deadline:
        time.sleep(0.05)
    assert marker.exists(), f"no stage wrote {marker.name}"
    return int(marker.read_text())


@pytest.mark.slow
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGHUP], ids=lambda s: s.name)
def test_run_pipeline_interrupt_leaves_no_process_and_resumes(
    tmp_path: Path, dvc_dir: Path, signum: signal.Signals
) -> None:
    _tiny_repo(tmp_path, dvc_dir)
    (tmp_path / "hold").touch()
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}"}
    cmd = [
        sys.executable,
        "-m",
        "snake_trex.cli",
        "run-pipeline",
        "--jobs",
        "2",
        "--root",
        str(tmp_path),
        "--timing",
        str(tmp_path / "timing.json"),
        "--logs",
        str(tmp_path / "logs"),
    ]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    groups: list[int] = []
    try:
        deadline = time.time() + 60
        groups.append(_group_of(tmp_path / "started", proc, deadline))  # 'slow' runs
        groups.append(_group_of(tmp_path / "quick_group", proc, deadline))
        while _running_in_group(groups[1]) and time.time() < deadline:
            time.sleep(0.05)  # 'quick' has finished: its dvc has committed it and exited
        proc.send_signal(signum)
        _, err = proc.communicate(timeout=60)
        assert proc.returncode == 128 + signum, err
        assert f"interrupted ({signum.name})" in err and "stopped slow;" in err, err
        assert "again to resume" in err and "Traceback" not in err
        timing = json.loads((tmp_path / "timing.json").read_text())
        assert timing["interrupted"] is True
        codes = {s["stage"]: s["returncode"] for s in timing["stages"]}
        assert codes["quick"] == 0 and codes["slow"] != 0
        assert _running_in_group(groups[0]) == []  # dvc and the stage command have ended
        assert not (tmp_path / "slow.txt").exists()
        # a second run resumes: 'slow' runs (not held now); 'quick', which DVC committed,
        # is not run again
        (tmp_path / "hold").unlink()
        again = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=120)
        assert again.returncode == 0, again.stderr
        assert (tmp_path / "slow.txt").read_text() == "x"
        assert (tmp_path / "quick_runs").read_text() == "."
        assert json.loads((tmp_path / "timing.json").read_text())["interrupted"] is False
    finally:  # a failed test leaves no process behind either
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        for group in groups:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(group, signal.SIGKILL)


def test_run_pipeline_starts_only_what_dvc_status_finds_changed_and_its_downstream(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, dvc_dir: Path
) -> None:
    """One ``dvc status`` first: an up-to-date stage is not started; a changed one is, with
    every stage downstream of it, though status found those up to date (their dep, the
    changed stage's output, changes only when it runs)."""
    shutil.copytree(dvc_dir, tmp_path / ".dvc")
    (tmp_path / "in.txt").write_text("1\n")
    (tmp_path / "dvc.yaml").write_text(
        "stages:\n"
        "  a: {cmd: cp in.txt a.txt, deps: [in.txt], outs: [a.txt]}\n"
        "  b:\n"
        "    foreach: [1, 2]\n"
        "    do: {cmd: 'cp a.txt b${item}.txt', deps: [a.txt], outs: ['b${item}.txt']}\n"
        "  c: {cmd: echo c > c.txt, outs: [c.txt]}\n"
    )
    monkeypatch.setenv("PATH", f"{Path(sys.executable).parent}:{os.environ['PATH']}")
    args = ["run-pipeline", "--root", str(tmp_path), "--timing", "t.json", "--logs", "logs"]

    def run() -> tuple[set[str], int]:
        result = CliRunner().invoke(app, args)
        assert result.exit_code == 0, result.output
        timing = json.loads((tmp_path / "t.json").read_text())
        assert all(s["returncode"] == 0 for s in timing["stages"])
        return {s["stage"] for s in timing["stages"]}, timing["up_to_date"]

    assert run() == ({"a", "b@1", "b@2", "c"}, 0)
    assert run() == (set(), 4)  # nothing started, not even a dvc process
    (tmp_path / "in.txt").write_text("2\n")  # status: a changed, b@1 and b@2 not (yet)
    assert run() == ({"a", "b@1", "b@2"}, 1)
    assert (tmp_path / "b1.txt").read_text() == (tmp_path / "b2.txt").read_text() == "2\n"
    (tmp_path / "b2.txt").unlink()  # an output gone: its stage runs (DVC restores it)
    assert run() == ({"b@2"}, 3)
    assert (tmp_path / "b2.txt").read_text() == "2\n"


def test_a_status_dvc_cannot_lock_counts_every_stage_changed(
    monkeypatch: pytest.MonkeyPatch,
    caplog: pytest.LogCaptureFixture,
    tmp_path: Path,
    dvc_dir: Path,
) -> None:
    """Another DVC process holding an output: no stage is taken for up to date."""
    from dvc.lock import LockError
    from dvc.repo import Repo

    from snake_trex.pipeline.parallel import changed_stages

    _tiny_repo(tmp_path, dvc_dir)

    def busy(*_args, **_kwargs):  # type: ignore[no-untyped-def]
        raise LockError("'quick.txt' is busy, it is being blocked by:\n(PID 1): dvc repro")

    monkeypatch.setattr(Repo, "status", busy)
    assert changed_stages(tmp_path) == {"quick", "slow"}
    assert "dvc status: 'quick.txt' is busy" in caplog.text  # the one line of DVC's message


def test_dvc_sends_no_usage_report_from_this_repository(monkeypatch: pytest.MonkeyPatch) -> None:
    """``core.analytics false`` in .dvc/config: no report process after each dvc command
    (every stage of ``repro run-pipeline`` is one), here or in a clone."""
    from dvc.analytics import is_enabled

    monkeypatch.delenv("DVC_NO_ANALYTICS", raising=False)
    monkeypatch.chdir(ROOT)
    assert not is_enabled()
