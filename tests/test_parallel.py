"""The parallel stage runner: dependency order, the jobs limit, and clean interrupts."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from snake_trex.pipeline.parallel import Stop, critical_path_order, schedule, topological_order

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


def _tiny_repo(root: Path) -> None:
    subprocess.run(["dvc", "init", "--no-scm", "-q"], cwd=root, check=True)
    (root / "dvc.yaml").write_text(
        "stages:\n"
        "  slow:\n"
        "    cmd: python -c \"import time; time.sleep(60); open('slow.txt', 'w').write('x')\"\n"
        "    outs: [slow.txt]\n"
        "  quick:\n"
        "    cmd: python -c \"open('quick.txt', 'w').write('y')\"\n"
        "    outs: [quick.txt]\n"
    )


@pytest.mark.slow
def test_run_pipeline_interrupt_leaves_no_process_and_resumes(tmp_path: Path) -> None:
    _tiny_repo(tmp_path)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}:{os.environ['PATH']}"}
    cmd = [
        sys.executable,
        "-m",
        "snake_trex.cli",
        "run-pipeline",
        "--root",
        str(tmp_path),
        "--timing",
        str(tmp_path / "timing.json"),
        "--logs",
        str(tmp_path / "logs"),
    ]
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not (tmp_path / "quick.txt").exists() and time.time() < deadline:
        time.sleep(0.2)
    time.sleep(2.0)  # 'slow' is running now
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "interrupted (SIGTERM)" in err and "again to resume" in err and "Traceback" not in err
    timing = json.loads((tmp_path / "timing.json").read_text())
    assert timing["interrupted"] is True
    # no stage process is left: nothing sleeps in the repository any more
    ps = subprocess.run(["ps", "-eo", "args"], capture_output=True, text=True).stdout
    assert "time.sleep(60)" not in ps
    assert not (tmp_path / "slow.txt").exists()
    # DVC's state is consistent: 'quick' is up to date, 'slow' is what is left to do
    status = subprocess.run(
        ["dvc", "status"], cwd=tmp_path, capture_output=True, text=True, env=env
    )
    assert "slow" in status.stdout and "quick" not in status.stdout
