"""The calibration report: agent rows, the goal's verdict, same bytes, bad inputs exit 2."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.commands.calibration import OUTPUTS
from snake_trex.config import merge_overrides, read_yaml
from snake_trex.report.calibration_files import load_task
from snake_trex.report.calibration_render import CSV_COLUMNS, render_ranking
from snake_trex.report.calibration_summary import (
    AgentRow,
    RankingRow,
    demonstration_summary,
    goal_verdict,
    learned_return_end,
)
from snake_trex.rl.curves import format_curve

runner = CliRunner()

TASK = "halfcheetah"
N_TRAIN = 4
# checkpoint order is not timestep order: the training set is timesteps 1000-4000
TIMESTEPS = [3000, 1000, 2000, 4000, 6000, 5000]
RETURNS = [30.0, 10.0, 20.0, 40.0, 90.0, 70.0]  # training: best 40, mean 25
UNTRAINED = -5.0


def _summary(ret: float, distance: float) -> dict:
    return {
        "distance_mean": distance,
        "distance_std": 0.1,
        "power_reward_mean": None,
        "power_reward_std": None,
        "ground_truth_return_mean": ret,
        "ground_truth_return_std": 1.0,
        "n_moved_min_distance": 5,
    }


def _evaluation(mean_action: float, sampled: float, **keys: object) -> dict:
    return {
        **keys,
        "table_protocol": "mean_action",
        "protocols": {
            "mean_action": {"episodes": [], "summary": _summary(mean_action, mean_action / 10)},
            "sampled": {"episodes": [], "summary": _summary(sampled, sampled / 10)},
        },
        "provenance": {"stage": "evaluate_policy"},
    }


def _write(path: Path, payload: object) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(payload))


def _curve(learned: list[float]) -> str:
    rows = [
        {
            "timestep": 100 * (i + 1),
            "episode": i,
            "learned_return": v,
            "ground_truth_return": 2 * v,
            "distance": 0.1,
            "action_std": 0.5,
        }
        for i, v in enumerate(learned)
    ]
    return format_curve(rows)


def make_results(
    root: Path,
    trex: tuple[float, ...] = (50.0, 45.0, 41.0, 10.0, 0.0),
    thesis: tuple[float, ...] = (1.0, 2.0),
    untrained: float = UNTRAINED,
    curve_length: int = 12,
) -> Path:
    """A results directory of one task: demonstrations, two settings' agents, controls."""
    base = root / "results" / TASK
    _write(
        base / "metrics" / "demonstrations.json",
        {"timestep": TIMESTEPS, "distance": [1.0] * 6, "return": RETURNS, "provenance": {}},
    )
    for setting, returns in (("trex", trex), ("thesis", thesis)):
        for agent, ret in enumerate(returns):
            name = f"pair_{agent}"
            _write(
                base / "metrics" / setting / f"{name}.json",
                _evaluation(ret, ret - 1.0, approach="pair", agent=agent, net_seed=0),
            )
            learned = [float(agent * 100 + i) for i in range(curve_length)]
            curve = base / "curves" / setting / f"{name}.tsv"
            curve.parent.mkdir(parents=True, exist_ok=True)
            curve.write_text(_curve(learned))
    for kind, ret in (("untrained", untrained), ("ground_truth", 200.0)):
        _write(base / "metrics" / "control" / f"{kind}.json", _evaluation(ret, ret, control=kind))
    return root / "results"


STATISTICS = {"bootstrap_reps": 40, "confidence": 0.95, "seed": 0, "profile_points": 11}
"""The report's statistics in the tests: few resamples (the bookkeeping, not coverage)."""


def _params_file(path: Path, overrides: dict) -> Path:
    path.write_text(yaml.safe_dump(merge_overrides(read_yaml(ROOT / "params.yaml"), overrides)))
    return path


@pytest.fixture
def params(tmp_path: Path) -> Path:
    """The report's params: n_train and statistics."""
    return _params_file(
        tmp_path / "params.yaml", {"data": {"n_train": N_TRAIN}, "statistics": STATISTICS}
    )


def declare(directory: Path, **settings: dict) -> list[str]:
    """``--setting`` options of params files that declare each setting's keys."""
    args = []
    for name, overrides in settings.items():
        n = len(list(directory.glob(f"setting_{name}_*.yaml")))  # a new file every call
        path = _params_file(directory / f"setting_{name}_{n}.yaml", overrides)
        args += ["--setting", f"{name}={path}"]
    return args


def two_settings(directory: Path) -> list[str]:
    """The settings of :func:`make_results`: trex (5 Pair agents), thesis (2)."""
    return declare(
        directory,
        trex={"reward_net": {"approaches": ["pair"]}},
        thesis={"reward_net": {"approaches": ["pair"]}, "policy": {"agents": [0, 1]}},
    )


def _run(results: Path, params: Path, out: Path, settings: list[str] | None = None):  # type: ignore[no-untyped-def]
    if settings is None:
        settings = two_settings(params.parent)
    args = ["calibration-report", "--results", str(results), "--task", TASK, *settings]
    return runner.invoke(app, [*args, "--params", str(params), "--out-dir", str(out)])


EXPECTED = {
    "trex": [("pair", a) for a in range(5)],
    "thesis": [("pair", 0), ("pair", 1)],
}
"""What :func:`two_settings` declares, for ``load_task``."""


def _row(setting: str, agent: int, ret: float) -> AgentRow:
    return AgentRow(TASK, setting, "pair", agent, ret, ret, 0.0, 0.0, math.nan)


# ------------------------------------------------------------------ pure functions


def test_demonstration_summary_takes_the_first_n_train_by_timestep() -> None:
    s = demonstration_summary(RETURNS, N_TRAIN, TIMESTEPS)
    assert (s.train_best, s.train_mean) == (40.0, 25.0)
    assert (s.all_best, s.all_mean, s.n_all) == (90.0, 260.0 / 6, 6)
    # without timesteps the checkpoint order is the timestep order
    s = demonstration_summary(RETURNS, 2)
    assert (s.train_best, s.train_mean) == (30.0, 20.0)
    with pytest.raises(ValueError, match="n_train = 7"):
        demonstration_summary(RETURNS, 7)


def test_learned_return_end_is_the_mean_of_the_last_ten_episodes() -> None:
    assert learned_return_end([float(i) for i in range(20)]) == pytest.approx(14.5)
    assert learned_return_end([1.0, 3.0]) == 2.0
    assert math.isnan(learned_return_end([]))


def test_agent_rows(tmp_path: Path) -> None:
    from snake_trex.report.calibration_summary import agent_rows

    inputs = load_task(make_results(tmp_path), TASK, EXPECTED)
    rows = agent_rows(TASK, inputs.agents, inputs.learned_returns)
    assert [(r.setting, r.agent) for r in rows] == [("trex", a) for a in range(5)] + [
        ("thesis", 0),
        ("thesis", 1),
    ]
    first = rows[0]
    assert first.task == TASK and first.approach == "pair"
    assert first.true_return_mean_action == 50.0 and first.true_return_sampled == 49.0
    assert first.distance_mean_action == 5.0 and first.distance_sampled == 4.9
    assert first.learned_return_end == pytest.approx(6.5)  # mean of 2..11
    assert rows[1].learned_return_end == pytest.approx(106.5)
    # an agent without a curve row has no learned return
    assert math.isnan(agent_rows(TASK, inputs.agents[:1], {})[0].learned_return_end)


def test_goal_passes_with_three_of_five_above_and_all_above_untrained() -> None:
    rows = [_row("trex", a, r) for a, r in enumerate((50.0, 45.0, 41.0, 10.0, 0.0))]
    rows.append(_row("thesis", 0, -100.0))  # another setting does not count
    v = goal_verdict(rows, best_demo=40.0, untrained_return=UNTRAINED)
    assert (v.n_agents, v.n_above_best_demo, v.all_above_untrained, v.passed) == (5, 3, True, True)
    assert v.below_untrained == ()


def test_goal_fails_with_two_of_five_above() -> None:
    rows = [_row("trex", a, r) for a, r in enumerate((50.0, 45.0, 40.0, 10.0, 0.0))]
    v = goal_verdict(rows, best_demo=40.0, untrained_return=UNTRAINED)
    # equal to the best demonstration is not above it
    assert (v.n_above_best_demo, v.all_above_untrained, v.passed) == (2, True, False)


def test_goal_fails_with_an_agent_below_the_untrained_control() -> None:
    rows = [_row("trex", a, r) for a, r in enumerate((50.0, 45.0, 41.0, 42.0, -6.0))]
    v = goal_verdict(rows, best_demo=40.0, untrained_return=UNTRAINED)
    assert (v.n_above_best_demo, v.all_above_untrained, v.passed) == (4, False, False)
    assert v.below_untrained == ("trex/pair_4",)
    assert not goal_verdict(rows, 40.0, UNTRAINED, setting="thesis").passed  # no agents


# --------------------------------------------------------------------- the command


def test_command_writes_the_report(tmp_path: Path, params: Path) -> None:
    out = tmp_path / "out"
    result = _run(make_results(tmp_path), params, out)
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUTS)
    lines = (out / "agents.csv").read_text().splitlines()
    assert lines[0] == ",".join(CSV_COLUMNS)
    assert lines[1] == "halfcheetah,trex,pair,0,50.00,49.00,5.00,4.90,6.50"
    assert len(lines) == 1 + 7
    summary = json.loads((out / "summary.json").read_text())
    assert summary["demonstrations"]["train_best"] == 40.0
    assert summary["demonstrations"]["train_mean"] == 25.0
    assert summary["controls"]["untrained"]["true_return_mean_action"] == UNTRAINED
    assert summary["goal_passed"] is True
    assert summary["verdicts"]["trex"]["n_above_best_demo"] == 3
    assert summary["verdicts"]["thesis"]["passed"] is False
    section = (out / "section.md").read_text()
    assert section.startswith("## halfcheetah\n")
    assert "| trex | pair | 0 | 50.00 | 49.00 | 5.00 | 4.90 | 6.50 |" in section
    assert "trex (the goal's setting): 3 of 5 agents above" in section and "**passed**" in section
    assert (out / "agents.png").read_bytes().startswith(b"\x89PNG")


def test_same_inputs_give_the_same_bytes(tmp_path: Path, params: Path) -> None:
    results = make_results(tmp_path)
    outs = [tmp_path / "a", tmp_path / "b"]
    for out in outs:
        assert _run(results, params, out).exit_code == 0
    for name in OUTPUTS:
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name


def test_command_reports_a_failed_goal(tmp_path: Path, params: Path) -> None:
    out = tmp_path / "out"
    result = _run(make_results(tmp_path, untrained=20.0), params, out)
    assert result.exit_code == 0, result.output
    assert "goal failed" in result.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["goal_passed"] is False
    assert summary["verdicts"]["trex"]["below_untrained"] == ["trex/pair_3", "trex/pair_4"]


def _break(base: Path, case: str) -> Path:
    """Spoil one input of the results ``base`` (``<results>/<task>``); the path to name."""
    metrics = base / "metrics"
    agent = metrics / "trex" / "pair_1.json"
    if case == "missing task":
        import shutil

        shutil.rmtree(base)
        return base
    if case == "missing demonstrations":
        (metrics / "demonstrations.json").unlink()
        return metrics / "demonstrations.json"
    if case == "malformed JSON":
        agent.write_text("{not json")
        return agent
    if case == "no protocols":
        data = json.loads(agent.read_text())
        del data["protocols"]
        agent.write_text(json.dumps(data))
        return agent
    if case == "string return":
        data = json.loads(agent.read_text())
        data["protocols"]["sampled"]["summary"]["ground_truth_return_mean"] = "high"
        agent.write_text(json.dumps(data))
        return agent
    if case == "wrong agent in file":
        data = json.loads(agent.read_text())
        data["agent"] = 7
        agent.write_text(json.dumps(data))
        return agent
    if case == "not an object":
        agent.write_text("[1, 2]")
        return agent
    if case == "missing curve":
        curve = base / "curves" / "trex" / "pair_1.tsv"
        curve.unlink()
        return curve
    if case == "bad curve":
        curve = base / "curves" / "thesis" / "pair_0.tsv"
        curve.write_text("a\tb\n1\t2\n")
        return curve
    if case == "missing untrained control":
        (metrics / "control" / "untrained.json").unlink()
        return metrics / "control" / "untrained.json"
    if case == "demonstrations of unequal length":
        _write(metrics / "demonstrations.json", {"timestep": [1, 2], "return": [1.0]})
        return metrics / "demonstrations.json"
    if case == "too few demonstrations":
        _write(metrics / "demonstrations.json", {"timestep": [1, 2], "return": [1.0, 2.0]})
        return metrics / "demonstrations.json"
    raise AssertionError(case)


BAD_INPUTS = (
    "missing task",
    "missing demonstrations",
    "malformed JSON",
    "no protocols",
    "string return",
    "wrong agent in file",
    "not an object",
    "missing curve",
    "bad curve",
    "missing untrained control",
    "demonstrations of unequal length",
    "too few demonstrations",
)


@pytest.mark.parametrize("case", BAD_INPUTS)
def test_bad_input_exits_2_with_one_line_and_writes_nothing(
    tmp_path: Path, params: Path, case: str
) -> None:
    results = make_results(tmp_path)
    named = _break(results / TASK, case)
    out = tmp_path / "out"
    cli_one_line_exit_2(_run(results, params, out), prefix=f"error: {named}: ")
    assert not out.exists()


def test_bad_params_exit_2_and_write_nothing(tmp_path: Path) -> None:
    out = tmp_path / "out"
    result = _run(make_results(tmp_path), tmp_path / "missing.yaml", out)
    cli_one_line_exit_2(result, "missing.yaml", prefix="error: ")
    assert not out.exists()


def test_ranking_rows_measure_extrapolation_above_the_best_training_demonstration() -> None:
    from snake_trex.report.calibration_summary import ranking_rows

    nets = [
        {"spearman_train": 0.9, "spearman_test": 0.5, "predicted_returns": [1, 2, 3, 4, 5, 2]},
        {"spearman_train": 0.7, "spearman_test": -0.5, "predicted_returns": [4, 3, 2, 1, 0, 0]},
    ]
    (row,) = ranking_rows({"trex": {"trex_pair": nets}}, n_train=4)
    assert (row.n_nets, row.spearman_train, row.spearman_test) == (2, 0.8, 0.0)
    # net 0: one of its two test demonstrations (5) above its best training one (4); net 1: none
    assert row.test_above_train == 0.25


def test_the_report_renders_the_ranking_files(tmp_path: Path, params: Path) -> None:
    results = make_results(tmp_path)
    record = {"spearman_train": 1.0, "spearman_test": 0.5, "predicted_returns": [0.0] * 6}
    _write(results / TASK / "ranking" / "trex.json", {"nets": {"pair": {"0": record}}})
    out = tmp_path / "out"
    assert _run(results, params, out).exit_code == 0
    assert "| trex | pair | 1 | 1.00 | 0.50 | 0.00 |" in (out / "section.md").read_text()
    _write(results / TASK / "ranking" / "trex.json", {"nets": {"pair": {"0": {"x": 1}}}})
    cli_one_line_exit_2(_run(results, params, tmp_path / "out2"), "trex.json", prefix="error: ")
    assert not (tmp_path / "out2").exists()


def test_the_section_s_tables_are_written_byte_for_byte(tmp_path: Path, params: Path) -> None:
    out = tmp_path / "out"
    assert _run(make_results(tmp_path), params, out).exit_code == 0
    blocks = (out / "section.md").read_text().split("\n\n")
    tables = [block.split("\n") for block in blocks if block.startswith("|")]
    assert tables[0] == [  # the agents' (the question's: test_calibration_question.py)
        "| setting | approach | agent | true return (mean action) | true return (sampled) "
        "| x distance (mean action) | x distance (sampled) | learned return (end) |",
        "|---|---|---|---|---|---|---|---|",
        "| trex | pair | 0 | 50.00 | 49.00 | 5.00 | 4.90 | 6.50 |",
        "| trex | pair | 1 | 45.00 | 44.00 | 4.50 | 4.40 | 106.50 |",
        "| trex | pair | 2 | 41.00 | 40.00 | 4.10 | 4.00 | 206.50 |",
        "| trex | pair | 3 | 10.00 | 9.00 | 1.00 | 0.90 | 306.50 |",
        "| trex | pair | 4 | 0.00 | -1.00 | 0.00 | -0.10 | 406.50 |",
        "| thesis | pair | 0 | 1.00 | 0.00 | 0.10 | 0.00 | 6.50 |",
        "| thesis | pair | 1 | 2.00 | 1.00 | 0.20 | 0.10 | 106.50 |",
    ]
    rows = [
        RankingRow("trex", "pair", 2, 1.0, math.nan, 0.25),
        RankingRow("x", "y", 1, -1.0, 1.0, 0.0),
    ]
    assert render_ranking(rows)[-4:] == [  # a NaN mean is an empty cell
        "| setting | approach | nets | Spearman train | Spearman test | test above best train |",
        "|---|---|---|---|---|---|",
        "| trex | pair | 2 | 1.00 |  | 0.25 |",
        "| x | y | 1 | -1.00 | 1.00 | 0.00 |",
    ]


def test_the_page_holds_every_section_and_bad_sections_exit_2(tmp_path: Path) -> None:
    a, b = tmp_path / "a.md", tmp_path / "b.md"
    a.write_text("## halfcheetah\n")
    b.write_bytes(b"\xff\xfe")
    out = tmp_path / "results.md"
    result = runner.invoke(app, ["calibration-page", "--section", str(a), "--out", str(out)])
    assert result.exit_code == 0 and out.read_text().endswith("\n## halfcheetah\n")
    assert out.read_text().startswith("# Calibration results")
    args = ["calibration-page", "--section", str(a), "--section", str(b), "--out", str(out)]
    result = runner.invoke(app, [*args[:-1], str(tmp_path / "new.md")])
    cli_one_line_exit_2(result, "b.md", prefix="error: ")
    assert not (tmp_path / "new.md").exists()
