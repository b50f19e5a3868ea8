"""The calibration's settings of issue 27 (docs/calibration.md): T-REX's recipe with
triplets and with the thesis' timestep labels, generated from each task's trex params;
the report's statistics; bad input on the new files; the switch settings' own study."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import merge_overrides, parse_params, read_yaml
from snake_trex.report.calibration_question import plan_settings

runner = CliRunner()
PARAMS = ROOT / "calibration" / "params"
TASKS = ("halfcheetah", "hopper")
RECIPE = {  # setting: (approaches, loss)
    "trex_triplet": (["trex_triplet"], "plackett_luce"),
    "trex_timestep_pair": (["pair"], "bradley_terry"),
    "trex_timestep_triplet": (["triplet", "naive_triplet"], "plackett_luce"),
}
DVC = yaml.safe_load((ROOT / "calibration" / "dvc.yaml").read_text())["stages"]


@pytest.mark.parametrize("task", TASKS)
def test_each_new_setting_is_trex_with_its_overlay_and_shares_its_recipe(task: str) -> None:
    trex = read_yaml(PARAMS / f"{task}_trex.yaml")
    declared = [("trex", parse_params(trex).model_dump(mode="json"))]
    for setting, (approaches, loss) in RECIPE.items():
        data = read_yaml(PARAMS / f"{task}_{setting}.yaml")
        overlay = read_yaml(PARAMS / "trex_recipe" / f"{setting}.yaml")
        assert data == merge_overrides(trex, overlay)
        assert (data["reward_net"]["approaches"], data["reward_net"]["loss"]) == (approaches, loss)
        assert data["reward_net"]["seeds"] == [0, 1, 2, 3, 4]
        assert data["policy"]["agents"] == [0, 1, 2, 3, 4]  # 5 agents of 1 M steps
        assert data["policy"]["total_timesteps"] == 1_000_000
        assert data["policy"]["reward_ensemble"] == "mean"
        declared.append((setting, parse_params(data).model_dump(mode="json")))
    assert {p.recipe for p in plan_settings(declared)} == {"trex"}


@pytest.mark.parametrize("task", TASKS)
def test_the_pipeline_runs_every_setting_and_reports_them_with_both_protocols(task: str) -> None:
    for setting, (approaches, _) in RECIPE.items():
        evaluate = DVC[f"evaluate_{setting}_{task}"]
        assert evaluate["matrix"] == {"approach": approaches, "agent": [0, 1, 2, 3, 4]}
        # the demonstrations of the committed calibration, the ensemble of the 5 nets
        assert DVC[f"reward_net_{setting}_{task}"]["deps"][0] == f"data/{task}/demonstrations.npz"
        assert DVC[f"policy_{setting}_{task}"]["deps"][0] == f"models/{task}/{setting}/reward"
    report = DVC[f"report_{task}"]
    for setting in ("trex", "thesis", *RECIPE):
        assert f"--setting {setting}=params/{task}_{setting}.yaml" in report["cmd"]
        assert {f"params/{task}_{setting}.yaml": None} in report["params"]
    assert f"--params params/{task}_thesis.yaml" in report["cmd"]
    assert not [s for s in DVC if "switch" in s]  # a study of their own
    statistics = read_yaml(PARAMS / f"{task}_thesis.yaml")["statistics"]
    assert statistics == {
        "bootstrap_reps": 2000,
        "confidence": 0.95,
        "seed": 0,
        "profile_points": 101,
    }


def test_every_calibration_params_file_is_valid() -> None:
    files = sorted(p for p in PARAMS.glob("*_*.yaml"))
    # HalfCheetah and Hopper: thesis, trex and issue 27's settings; Swimmer: thesis, trex
    assert len(files) == 2 * (2 + len(RECIPE)) + 2
    for path in files:
        result = runner.invoke(app, ["params", "--base", str(path)])
        assert result.exit_code == 0, (path, result.output)


def test_bad_settings_of_the_new_files_exit_2_naming_the_key(tmp_path: Path) -> None:
    from snake_trex.preference.approaches import APPROACHES, Approach, register_approach

    base = PARAMS / "hopper_trex_timestep_triplet.yaml"

    def refused(overlay: dict, named: str) -> None:
        path = tmp_path / "bad.yaml"
        path.write_text(yaml.safe_dump(merge_overrides(read_yaml(base), overlay)))
        cli_one_line_exit_2(runner.invoke(app, ["params", "--base", str(path)]), named)
        out, metrics = tmp_path / "net.pt", tmp_path / "net.json"
        args = ["train-reward", "--params", str(path), "--approach", "triplet", "--seed", "0"]
        args += ["--out", str(out), "--metrics", str(metrics)]
        cli_one_line_exit_2(runner.invoke(app, args), named)
        assert not out.exists() and not metrics.exists()

    # a loss that does not fit the tuple size: Bradley-Terry on triplets
    refused({"reward_net": {"loss": "bradley_terry"}}, "reward_net.loss: 'bradley_terry' takes")
    # Plackett-Luce with labels that give no order
    indifferent = Approach(
        name="test_only_indifferent_triplet",
        tuple_size=3,
        label_fn=lambda t: np.full(np.shape(t), 0.5, np.float32),
        orders=False,
    )
    try:
        register_approach(indifferent)
        refused(
            {"reward_net": {"approaches": ["triplet", indifferent.name]}},
            "reward_net.loss: 'plackett_luce' needs labels that order",
        )
    finally:
        APPROACHES.pop(indifferent.name, None)
    # an approach no registry knows
    refused({"reward_net": {"approaches": ["triplet", "quadruplet"]}}, "reward_net.approaches")
    # an approach the task's setting does not declare
    for command in ("train-reward", "train-policy"):
        args = [command, "--params", str(base), "--approach", "trex_pair", "--out", str(tmp_path)]
        args += (
            ["--seed", "0", "--metrics", str(tmp_path / "m.json")]
            if command == "train-reward"
            else ["--agent", "0"]
        )
        cli_one_line_exit_2(
            runner.invoke(app, args), "--approach: 'trex_pair' is not in reward_net"
        )


@pytest.mark.parametrize(
    ("statistics", "named"),
    [
        ({"bootstrap_reps": 0}, "statistics.bootstrap_reps"),
        ({"confidence": 1.5}, "statistics.confidence"),
        ({"confidence": 0.0}, "statistics.confidence"),
        ({"unknown": 1}, "statistics.unknown"),
    ],
)
def test_the_statistics_of_a_calibration_file_are_validated(
    tmp_path: Path, statistics: dict, named: str
) -> None:
    data = read_yaml(PARAMS / "halfcheetah_thesis.yaml")
    good = dict(data["statistics"])
    data["statistics"] = {**good, **statistics}
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    cli_one_line_exit_2(runner.invoke(app, ["params", "--base", str(path)]), named)
    del good["bootstrap_reps"]
    path.write_text(yaml.safe_dump({**data, "statistics": good}))
    cli_one_line_exit_2(
        runner.invoke(app, ["params", "--base", str(path)]), "statistics.bootstrap_reps: Field"
    )


def test_the_switch_study_keeps_its_results_and_provenance() -> None:
    study = ROOT / "studies" / "calibration_switches"
    stages = yaml.safe_load((study / "dvc.yaml").read_text())["stages"]
    declaration = read_yaml(study / "study.yaml")
    for switch in declaration["switches"]:
        setting = f"switch_{switch}"
        assert f"policy_{setting}_halfcheetah" in stages
        assert (study / "params" / f"halfcheetah_{setting}.yaml").is_file()
        records = sorted((study / "results" / "halfcheetah" / "metrics" / setting).glob("*.json"))
        assert len(records) == 3
        for record in records:  # produced by the calibration pipeline at 4113f5a
            provenance = yaml.safe_load(record.read_text())["provenance"]
            assert provenance["git_commit"].startswith("4113f5a")
    deps = stages["reward_net_switch_loss_halfcheetah"]["deps"]
    assert deps[0] == "../../calibration/data/halfcheetah/demonstrations.npz"
    assert (
        "--references ../../calibration/results/halfcheetah" in stages["report_halfcheetah"]["cmd"]
    )
    readme = (study / "results" / "README.md").read_text()
    assert "4113f5a" in readme and "0008658" in readme
    for name in ("section.md", "summary.json", "agents.csv", "profiles.png", "agents.png"):
        assert (study / "results" / "halfcheetah" / name).is_file()
    assert not list((ROOT / "calibration" / "results" / "halfcheetah" / "metrics").glob("switch_*"))
