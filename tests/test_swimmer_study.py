"""Study 4 on Swimmer-v5 (issue 28, item 3; docs/calibration.md, "Study 4 on Swimmer"):
its declaration as params, its pipeline, the ``swims`` criterion and the table's IQM, and
D-REX's roll-outs of the last training checkpoint."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from conftest import ROOT, agent_metrics, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import parse_params, read_yaml
from snake_trex.evaluation.controls import Stat
from snake_trex.pipeline import study_queue
from snake_trex.report.study import (
    CRITERIA,
    criterion,
    experiment_summary,
    normalised_iqm,
    study_rows,
    swim_summary,
)
from snake_trex.rl.checkpoints import Checkpoint
from snake_trex.rl.noise_rollout import last_checkpoint, last_training_checkpoint

runner = CliRunner()
STUDY = ROOT / "studies" / "swimmer"
DECLARATION = yaml.safe_load((STUDY / "study.yaml").read_text())
PARAMS = yaml.safe_load((STUDY / "params.yaml").read_text())
CALIBRATION = ROOT / "calibration" / "params"
DOCS_VARIANTS = {  # docs/calibration.md's table, key for key
    "observation": {},
    "observation_action": {"reward_net.inputs": "observation_action"},
    "transition": {"reward_net.inputs": "transition"},
    "relabel": {"relabel.rounds": 9, "relabel.pairs_per_round": 100},
    "drex": {
        "reward_net.demonstrations": "noise",
        "policy.reward_ensemble": "single",
        "policy.net_normalization": "none",
        "policy.ctrl_cost": 0.0,
    },
    "drex_trex_wrapper": {"reward_net.demonstrations": "noise"},
}


def _variant(name: str) -> dict:
    return study_queue.with_settings(PARAMS, DECLARATION["variants"][name]["set"])


def test_the_variants_are_the_declared_ones_in_order_and_valid_params() -> None:
    assert {n: v["set"] for n, v in DECLARATION["variants"].items()} == DOCS_VARIANTS
    assert list(DECLARATION["variants"]) == list(DOCS_VARIANTS)  # the base first
    for name in DOCS_VARIANTS:
        p = parse_params(_variant(name), f"variant {name}")
        assert p.env.task == "Swimmer-v5" and p.env.time_feature
        assert p.reward_net.seeds == (0, 1, 2) and p.policy.agents == (0, 1, 2)
        assert p.controls.kinds == ("untrained", "ground_truth")
        ensemble = "single" if name == "drex" else "mean"
        assert p.policy.reward_ensemble == ensemble, name
    assert DECLARATION["criterion"] == "swims"


def test_the_base_is_the_calibrations_trex_params_and_its_demonstrations_the_same() -> None:
    trex = read_yaml(CALIBRATION / "swimmer_trex.yaml")
    thesis = read_yaml(CALIBRATION / "swimmer_thesis.yaml")  # the calibration's demonstrate stage
    for section in ("env", "demonstrator", "rollout", "data"):
        assert PARAMS[section] == trex[section], section
    for section in ("env", "demonstrator", "rollout"):
        assert PARAMS[section] == thesis[section], section  # the same demonstrations' bytes
    changed = {k for k in trex if PARAMS[k] != trex[k]}
    assert changed == {"reward_net", "policy"}
    assert {k for k in trex["policy"] if PARAMS["policy"][k] != trex["policy"][k]} == {"agents"}
    assert {k for k in trex["reward_net"] if PARAMS["reward_net"][k] != trex["reward_net"][k]} == {
        "seeds"
    }


def test_the_pipeline_rolls_out_drex_from_the_last_training_checkpoint_and_has_no_probe() -> None:
    stages = yaml.safe_load((STUDY / "dvc.yaml").read_text())["stages"]
    assert "probe" not in stages
    assert stages["noise_rollout"]["cmd"].endswith("--last-training")
    assert "data.n_train" in stages["noise_rollout"]["params"]
    assert "--noise-demonstrations" in stages["reward_net"]["cmd"]
    summary = stages["summary"]
    assert (
        "--criterion swims" in summary["cmd"] and "metrics/demonstrations.json" in summary["deps"]
    )
    flat = {k for stage in stages.values() for k in stage.get("params", [])}
    assert "rollout.target_velocity" not in flat  # Swimmer's params have none: DVC would refuse
    for study in ("paper_scale", "remedies"):  # the snake's studies keep theirs
        snake = yaml.safe_load((ROOT / "studies" / study / "dvc.yaml").read_text())["stages"]
        assert "--criterion walks" in snake["summary"]["cmd"] and "probe" in snake


def test_queueing_the_base_first_with_its_keys_set() -> None:
    commands = study_queue.queue_commands(DECLARATION, [], False, Path("studies/swimmer"))
    assert [c[5] for c in commands] == list(DOCS_VARIANTS)
    assert commands[0][-2:] == ["observation", "studies/swimmer/dvc.yaml"]
    assert "studies/swimmer/params.yaml:policy.ctrl_cost=0.0" in commands[4]


def _row(distance: float, true_return: float) -> dict:
    return agent_metrics(distance, true_return, power_reward=float("nan"))


def test_an_agent_swims_above_the_best_training_demonstration_where_it_would_not_walk() -> None:
    untrained = Stat(10.0, 5.0)  # the snake's threshold: 25 and 1 m
    agents = {"a0": _row(0.5, 21.0), "a1": _row(0.4, 19.0), "a2": _row(2.0, 30.0)}
    truth = {"g0": _row(0.6, 40.0), "g1": _row(0.6, 35.0), "g2": _row(0.1, 5.0)}
    swim = swim_summary(agents, truth, untrained, best_demo=20.0)
    assert (swim["swimming"], swim["gt_swimming"], swim["yardstick_passes"]) == (2, 2, True)
    walk = experiment_summary(agents, truth, untrained, min_distance=1.0)
    assert (walk["walking"], walk["gt_walking"], walk["yardstick_passes"]) == (1, 0, False)
    assert swim_summary(agents, truth, untrained, best_demo=21.0)["swimming"] == 1  # strict
    records = {"observation": {"summary": swim, "status": "success"}}
    (row, *rest) = study_rows(DECLARATION["variants"], records, criterion("swims").count)
    assert row["rank"] == 1 and row["swimming"] == 2 and rest[0]["status"] == "not run"
    with pytest.raises(ValueError, match="criterion: expected one of walks, swims"):
        criterion("runs")
    assert set(CRITERIA) == {"walks", "swims"}


def test_the_iqm_of_normalised_scores_is_beside_the_count() -> None:
    truth = {"g": _row(1.0, 110.0)}
    agents = {"a0": _row(0.0, 10.0), "a1": _row(0.0, 60.0), "a2": _row(0.0, 110.0)}
    summary = swim_summary(agents, truth, Stat(10.0, 1.0), best_demo=50.0)
    got = normalised_iqm(summary, 200, 0.95, 0)
    assert got["iqm"] == pytest.approx(0.5)  # scores 0, 0.5, 1: the middle one
    assert got["iqm_low"] <= 0.5 <= got["iqm_high"]
    assert got == normalised_iqm(summary, 200, 0.95, 0)  # seeded
    flat = swim_summary(agents, {"g": _row(1.0, 5.0)}, Stat(10.0, 1.0), best_demo=50.0)
    assert normalised_iqm(flat, 200, 0.95, 0) == {}  # ground truth below untrained: no scale


def _checkpoints(n: int) -> list[Checkpoint]:
    return [Checkpoint(2500 * (i + 1), Path(f"m{i}"), Path(f"v{i}")) for i in reversed(range(n))]


def test_drex_acts_with_the_last_training_checkpoint_never_a_test_one() -> None:
    ckpts = _checkpoints(100)
    assert last_training_checkpoint(ckpts, 60).timestep == 150_000  # Swimmer's 60th
    assert last_checkpoint(ckpts).timestep == 250_000  # an extrapolation checkpoint
    for bad in (0, 101):
        with pytest.raises(ValueError, match=r"data\.n_train"):
            last_training_checkpoint(ckpts, bad)


def test_the_study_table_refuses_a_declaration_without_a_known_criterion(tmp_path: Path) -> None:
    bad = dict(DECLARATION, criterion="runs")
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(bad))
    (tmp_path / "exp.json").write_text("[]")
    args = ["study-table", "--study", str(tmp_path / "study.yaml"), "--exp-json"]
    result = runner.invoke(
        app, [*args, str(tmp_path / "exp.json"), "--out-dir", str(tmp_path / "o")]
    )
    cli_one_line_exit_2(result, "criterion: expected one of")
    no_stats = {k: v for k, v in DECLARATION.items() if k != "statistics"}
    (tmp_path / "study.yaml").write_text(yaml.safe_dump(no_stats))
    result = runner.invoke(
        app, [*args, str(tmp_path / "exp.json"), "--out-dir", str(tmp_path / "o")]
    )
    cli_one_line_exit_2(result, "'statistics'")
    assert not (tmp_path / "o").exists()
