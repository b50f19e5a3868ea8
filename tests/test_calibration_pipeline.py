"""The calibration pipeline (calibration/dvc.yaml, issue 19) runs: a smoke profile of its
Hopper chain, where episodes end early, through DVC in a scratch copy.

The whole pipeline's smoke profile (211 stages) is
``make calibrate-smoke``; here the stages one T-REX agent and one thesis agent need run:
demonstrator, roll-outs, the five T-REX nets and one Pair net, both agents, their
evaluation.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, repro_params, tracked_files

# with the study's DVC-experiment test, on the worker the snake DAG does not take
pytestmark = pytest.mark.xdist_group("calibration_and_study")

TARGETS = ("evaluate_trex_hopper@trex_pair-0", "evaluate_thesis_hopper@pair-0")


@pytest.fixture(scope="module")
def calibration_smoke(tmp_path_factory: pytest.TempPathFactory) -> Path:
    repo = tmp_path_factory.mktemp("calibration")
    for name in tracked_files():
        if name.startswith(("calibration/results/", "repro/", "data/", "models/")) or name in (
            "dvc.lock",
            "calibration/dvc.lock",
        ):
            continue  # committed results: the smoke run makes its own
        if name in ("dvc.yaml", "cross_task/dvc.yaml") or (
            name.startswith("studies/") and name.endswith("/dvc.yaml")
        ):
            continue  # the other pipelines, tested on their own (test_pipeline.py,
            # test_study.py, test_ranking_vs_rl.py): DVC would parse them again for every
            # stage it runs
        target = repo / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, target)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}

    def run(*cmd: str, cwd: Path = repo) -> subprocess.CompletedProcess[str]:
        return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)

    assert run("git", "init", "-q").returncode == 0
    # roll-outs in the stage's own process: two more processes would spend ~5 s importing
    # torch for 8 short episodes (the workers' path: test_rl.py and the snake DAG's smoke run)
    one_process = repo / "one_process.yaml"
    one_process.write_text("rollout: {workers: 1}\n")
    for params in sorted((repo / "calibration" / "params").glob("*_*.yaml")):
        for overlay in ("calibration/params/smoke.yaml", one_process.name):
            repro_params(repo, "--base", str(params), "--overlay", overlay, "--out", str(params))
    one_process.unlink()
    result = run("dvc", "repro", *TARGETS, cwd=repo / "calibration")
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    status = run("dvc", "status", *TARGETS, cwd=repo / "calibration")
    assert "up to date" in status.stdout, status.stdout
    return repo / "calibration"


@pytest.mark.slow
def test_the_hopper_chain_runs_and_reports_a_standard_task(calibration_smoke: Path) -> None:
    results = calibration_smoke / "results" / "hopper"
    demos = json.loads((results / "metrics" / "demonstrations.json").read_text())
    assert "power_reward" not in demos and len(demos["terminations"]) == 8
    assert sum(demos["terminations"]) > 0  # early checkpoints fall; the roll-outs go on
    for setting, agent in (("trex", "trex_pair_0"), ("thesis", "pair_0")):
        metrics = json.loads((results / "metrics" / setting / f"{agent}.json").read_text())
        assert metrics["task"] == "Hopper-v5" and metrics["power_reward"] is None
        summary = metrics["protocols"]["sampled"]["summary"]
        assert "power_reward_mean" not in summary and "terminations_mean" in summary
        assert (results / "curves" / setting / f"{agent}.tsv").is_file()
    agent = json.loads(
        (calibration_smoke / "models/hopper/trex/policy/trex_pair_0/agent.json").read_text()
    )
    assert agent["reward"]["net_normalization"] == "running_std"
    assert agent["reward"]["n_nets"] == 5 and agent["reward"]["ctrl_cost"] == 0.1
