"""Study 5 (issue 28, item 4; docs/rl.md, "Study 5"): study 4's variants on the snake,
declared before study 4's results. Its base is T-REX's recipe on the snake's params, its
variants study 4's key for key, its pipeline study 4's with the snake's probe and study
2's criterion."""

from __future__ import annotations

from pathlib import Path

import yaml

from conftest import ROOT, agent_metrics, cli_one_line_exit_2
from snake_trex.config import parse_params, read_yaml
from snake_trex.pipeline import study_queue

STUDY = ROOT / "studies" / "swimmer_on_snake"
DECLARATION = yaml.safe_load((STUDY / "study.yaml").read_text())
PARAMS = yaml.safe_load((STUDY / "params.yaml").read_text())
SWIMMER = yaml.safe_load((ROOT / "studies" / "swimmer" / "study.yaml").read_text())
CALIBRATION = ROOT / "calibration" / "params"


def _flat(tree: dict, prefix: str = "") -> dict:
    out: dict = {}
    for key, value in tree.items():
        if isinstance(value, dict):
            out.update(_flat(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


def test_the_variants_are_study_4s_key_for_key_in_its_order() -> None:
    assert list(DECLARATION["variants"]) == list(SWIMMER["variants"])
    for name, variant in DECLARATION["variants"].items():
        assert variant["set"] == SWIMMER["variants"][name]["set"], name
    assert DECLARATION["criterion"] == "walks" and SWIMMER["criterion"] == "swims"
    assert DECLARATION["statistics"] == SWIMMER["statistics"]


def test_the_base_is_the_snake_with_every_key_of_trex_recipe() -> None:
    """T-REX's recipe = the keys in which swimmer_trex.yaml differs from swimmer_thesis.yaml
    (but the number of nets and agents, which are the study's scale), at its values."""
    trex = _flat(read_yaml(CALIBRATION / "swimmer_trex.yaml"))
    thesis = _flat(read_yaml(CALIBRATION / "swimmer_thesis.yaml"))
    recipe = {
        k: v
        for k, v in trex.items()
        if thesis.get(k) != v and k not in ("reward_net.seeds", "policy.agents")
    }
    scale = _flat(DECLARATION["scale"])
    assert recipe and {k: scale[k] for k in recipe} == recipe
    extra = set(scale) - set(recipe)
    assert extra == {"reward_net.seeds", "policy.agents", "controls.kinds"}
    snake = read_yaml(ROOT / "params.yaml")
    for section in ("env", "demonstrator", "rollout"):  # the main pipeline's demonstrations
        assert PARAMS[section] == snake[section], section
    assert PARAMS["env"]["task"] == "snake"
    changed = {k for k, v in _flat(PARAMS).items() if _flat(snake).get(k) != v}
    assert changed == set(scale) - {k for k in scale if _flat(snake).get(k) == scale[k]}


def test_every_variant_is_valid_params_on_three_nets_and_agents() -> None:
    for name, variant in DECLARATION["variants"].items():
        p = parse_params(study_queue.with_settings(PARAMS, variant["set"]), f"variant {name}")
        assert p.reward_net.approaches == ("trex_pair",) and p.reward_net.seeds == (0, 1, 2)
        assert p.policy.agents == (0, 1, 2)
        assert p.controls.kinds == ("untrained", "ground_truth")


def test_the_pipeline_is_study_4s_with_the_snakes_probe_and_walks() -> None:
    stages = yaml.safe_load((STUDY / "dvc.yaml").read_text())["stages"]
    swimmer = yaml.safe_load((ROOT / "studies" / "swimmer" / "dvc.yaml").read_text())["stages"]
    assert set(stages) == set(swimmer) | {"probe"}
    assert "--criterion walks" in stages["summary"]["cmd"]
    assert stages["noise_rollout"]["cmd"].endswith("--last-training")
    assert "--noise-demonstrations" in stages["reward_net"]["cmd"]


def test_queueing_names_the_variants_with_their_keys() -> None:
    commands = study_queue.queue_commands(
        DECLARATION, ["observation", "transition"], False, Path("studies/swimmer_on_snake")
    )
    assert [c[5] for c in commands] == ["observation", "transition"]
    assert commands[1][-1] == "studies/swimmer_on_snake/dvc.yaml"
    assert 'studies/swimmer_on_snake/params.yaml:reward_net.inputs="transition"' in commands[1]


def test_queueing_without_variant_names_exits_2_with_one_line() -> None:
    import subprocess
    import sys

    out = subprocess.run(
        [sys.executable, str(STUDY / "queue_variants.py"), "--dry-run"],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert out.returncode == 2 and out.stdout == ""
    assert out.stderr.count("\n") == 1 and "study 4 carried" in out.stderr
    # and repro study-prewarm, by the same rule (study_queue.variant_settings)
    from typer.testing import CliRunner

    from snake_trex.cli import app

    before = (STUDY / "params.yaml").read_bytes()
    result = CliRunner().invoke(app, ["study-prewarm", "--study", str(STUDY / "study.yaml")])
    cli_one_line_exit_2(result, "study 4 carried")
    assert len(result.output.strip().splitlines()) == 1
    assert (STUDY / "params.yaml").read_bytes() == before and not (STUDY / "prewarm").exists()


def test_the_declared_statistics_put_the_iqm_beside_the_walking_count() -> None:
    """Study 5 declares study 4's ``statistics`` under study 2's ``walks``: its table gets
    the normalised score's IQM and the note, which study 2's and 3's tables (no
    ``statistics``) do not."""
    import pytest

    from snake_trex.evaluation.controls import Stat
    from snake_trex.report.study import (
        IQM_COLUMNS,
        criterion,
        experiment_summary,
        normalised_iqm,
        with_statistics,
    )

    walks = criterion("walks")
    with_iqm = with_statistics(walks)
    for columns in (with_iqm.markdown_columns, with_iqm.csv_columns):
        i = columns.index("mean_learned_return_end")
        assert columns[i + 1 : i + 4] == IQM_COLUMNS
    assert set(with_iqm.csv_columns) - set(walks.csv_columns) == set(IQM_COLUMNS)
    assert not set(IQM_COLUMNS) & set(walks.csv_columns) and not walks.normalised_iqm
    assert with_iqm.note is not None and "3 agents per variant" in with_iqm.note(3)
    assert with_statistics(criterion("swims")) == criterion("swims")  # has its own
    truth = {"g0": agent_metrics(4.0, 690.0), "g1": agent_metrics(4.5, 710.0)}
    agents = {
        "a0": agent_metrics(0.0, 31.0),
        "a1": agent_metrics(2.0, 365.5),
        "a2": agent_metrics(4.0, 700.0),
    }
    summary = experiment_summary(agents, truth, Stat(31.0, 1.0), min_distance=1.0)
    got = normalised_iqm(summary, 200, 0.95, 0)
    assert got["iqm"] == pytest.approx(0.5)  # scores 0, 0.5, 1 against 31 and 700


def test_the_study_table_of_study_5_has_the_iqm_columns(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from snake_trex.cli import app

    (tmp_path / "exp.json").write_text("[]")  # nothing recorded: every variant "not run"
    args = ["study-table", "--study", str(STUDY / "study.yaml"), "--exp-json"]
    result = CliRunner().invoke(
        app, [*args, str(tmp_path / "exp.json"), "--out-dir", str(tmp_path / "o")]
    )
    assert result.exit_code == 0, result.output
    header = (tmp_path / "o" / "study.csv").read_text().splitlines()[0].split(",")
    assert header[header.index("mean_learned_return_end") + 1 :][:3] == [
        "iqm",
        "iqm_low",
        "iqm_high",
    ]
    page = (tmp_path / "o" / "study.md").read_text()
    assert "| iqm | iqm_low | iqm_high |" in page and "too few to order variants" in page
