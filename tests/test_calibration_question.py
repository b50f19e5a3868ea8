"""The calibration report's "Does the ranking approach matter?" on synthetic records:
recipes, arms, normalised IQM, probability of improvement within a recipe, settings not
run named as such, the statistics' bad input."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import read_yaml
from snake_trex.evaluation.intervals import iqm, normalised_scores
from snake_trex.report.calibration_question import (
    Bootstrap,
    SettingPlan,
    answer,
    arms,
    plan_settings,
    recipe_key,
    trimmed,
)
from snake_trex.report.calibration_question_render import render_profiles, render_question
from snake_trex.report.calibration_summary import AgentRow, ControlMetrics, RankingRow
from test_calibration_report import TASK, _params_file, _run, declare, make_results, params

runner = CliRunner()
BOOT = Bootstrap(reps=40, confidence=0.95, seed=0, profile_points=11)
UNTRAINED, TRUTH, BEST_DEMO = 0.0, 100.0, 50.0

__all__ = ["params"]  # the fixture, imported for the command's tests


def _control(kind: str, ret: float) -> ControlMetrics:
    summary = {"ground_truth_return_mean": ret, "distance_mean": 0.0}
    return ControlMetrics(kind, summary, summary)


CONTROLS = {
    "untrained": _control("untrained", UNTRAINED),
    "ground_truth": _control("ground_truth", TRUTH),
}


def _rows(setting: str, approach: str, returns: list[float]) -> list[AgentRow]:
    return [
        AgentRow(TASK, setting, approach, i, r, r - 10.0, 0.0, 0.0, math.nan)
        for i, r in enumerate(returns)
    ]


def _plan(
    name: str, recipe: str, loss: str, approaches: tuple[str, ...], n: int = 5
) -> SettingPlan:
    return SettingPlan(name, recipe, loss, approaches, tuple(range(n)))


PLANS = [
    SettingPlan("trex", "trex", "bradley_terry", ("trex_pair",), (0, 1, 2, 3, 4)),
    _plan("trex_triplet", "trex", "plackett_luce", ("trex_triplet",)),
    _plan("trex_timestep_pair", "trex", "bradley_terry", ("pair",)),
    _plan("trex_timestep_triplet", "trex", "plackett_luce", ("triplet", "naive_triplet")),
    _plan("thesis", "thesis", "thesis_bce", ("pair", "naive_triplet"), n=3),
]

LOW, HIGH = [10.0, 20.0, 30.0, 40.0, 45.0], [60.0, 70.0, 80.0, 90.0, 95.0]
ROWS = (
    _rows("trex", "trex_pair", LOW)
    + _rows("trex_triplet", "trex_triplet", HIGH)
    + _rows("trex_timestep_pair", "pair", [20.0, 60.0, 40.0, 80.0, 55.0])
    + _rows("trex_timestep_triplet", "triplet", [30.0, 70.0, 50.0, 60.0, 25.0])
    + _rows("trex_timestep_triplet", "naive_triplet", [10.0, 90.0, 40.0])  # agents 3, 4 not run
    + _rows("thesis", "pair", [-5.0, -1.0, 2.0])
    + _rows("thesis", "naive_triplet", [-3.0, 1.0, 3.0])
)


def _answer(controls=CONTROLS, ranking=()):  # type: ignore[no-untyped-def]
    return answer(arms(PLANS, ROWS), controls, BEST_DEMO, list(ranking), BOOT, "mean_action")


RANKING = (RankingRow("trex", "trex_pair", 5, 0.9, 0.5, 0.2, 0.95, 0.8, 0.85, 0.4),)
ANSWER = _answer(ranking=RANKING)
"""The answer on :data:`ROWS`, computed once (the bootstraps take a second)."""


# ------------------------------------------------------------------ recipes and arms


def test_settings_that_differ_only_in_approaches_and_loss_share_a_recipe() -> None:
    trex = read_yaml(ROOT / "calibration" / "params" / "halfcheetah_trex.yaml")
    thesis = read_yaml(ROOT / "calibration" / "params" / "halfcheetah_thesis.yaml")
    listwise = {
        **trex,
        "reward_net": {**trex["reward_net"], "approaches": ["triplet"], "loss": "plackett_luce"},
    }
    cost = {**trex, "policy": {**trex["policy"], "ctrl_cost": 0.0}}
    plans = plan_settings(
        [("trex", trex), ("thesis", thesis), ("listwise", listwise), ("cost", cost)]
    )
    assert [(p.name, p.recipe) for p in plans] == [
        ("trex", "trex"),
        ("thesis", "thesis"),
        ("listwise", "trex"),
        ("cost", "cost"),
    ]
    assert plans[2].loss == "plackett_luce" and plans[2].approaches == ("triplet",)
    assert plans[0].agents == (0, 1, 2, 3, 4) and plans[1].agents == (0, 1, 2)
    # the report's own statistics are no part of a recipe
    assert recipe_key({**thesis, "statistics": None}) == recipe_key(thesis)
    with pytest.raises(ValueError, match="'trex' is declared twice"):
        plan_settings([("trex", trex), ("trex", trex)])


def test_arms_carry_their_label_rule_tuple_size_and_the_agents_not_run() -> None:
    by_name = {a.name: a for a in arms(PLANS, ROWS)}
    assert list(by_name)[:5] == [
        "trex/trex_pair",
        "trex_triplet/trex_triplet",
        "trex_timestep_pair/pair",
        "trex_timestep_triplet/triplet",
        "trex_timestep_triplet/naive_triplet",
    ]  # grouped by recipe: the thesis' arms last
    pair, naive = by_name["trex/trex_pair"], by_name["trex_timestep_triplet/naive_triplet"]
    assert (pair.labels, pair.tuple_size, pair.complete) == ("return", 2, True)
    assert (naive.labels, naive.tuple_size, naive.missing, naive.complete) == (
        "timestep",
        3,
        (3, 4),
        False,
    )
    assert pair.returns["sampled"] == tuple(r - 10.0 for r in LOW)
    assert trimmed(5) == 1 and trimmed(3) == 0


# ------------------------------------------------------------------ the statistics


def test_iqm_of_the_normalised_scores_and_agents_above_the_best_demonstration() -> None:
    a = ANSWER
    point = a.iqm["trex_triplet/trex_triplet"]["mean_action"]
    assert point.point == pytest.approx(iqm(normalised_scores(HIGH, UNTRAINED, TRUTH)))
    assert point.low <= point.point <= point.high
    assert a.iqm["trex/trex_pair"]["sampled"].point == pytest.approx(
        iqm(normalised_scores([r - 10.0 for r in LOW], UNTRAINED, TRUTH))
    )
    # sampled: 60 - 10 is not above 50
    assert a.above_best["trex_triplet/trex_triplet"] == {"mean_action": 5, "sampled": 4}
    assert a.above_best["trex/trex_pair"] == {"mean_action": 0, "sampled": 0}
    assert "trex_timestep_triplet/naive_triplet" not in a.iqm  # agents not run: no IQM


def test_triplet_over_pair_within_a_recipe_and_label_rule() -> None:
    a = ANSWER
    head = {(c.x, c.y): c for c in a.headline}
    assert set(head) == {
        ("trex_triplet/trex_triplet", "trex/trex_pair"),  # T-REX's labels
        ("trex_timestep_triplet/triplet", "trex_timestep_pair/pair"),  # the timestep labels
        ("trex_timestep_triplet/naive_triplet", "trex_timestep_pair/pair"),
        ("thesis/naive_triplet", "thesis/pair"),
    }
    separated = head[("trex_triplet/trex_triplet", "trex/trex_pair")]
    assert separated.interval.point == 1.0 and separated.reading == "x"  # every agent above
    overlapping = head[("trex_timestep_triplet/triplet", "trex_timestep_pair/pair")]
    assert overlapping.interval.low <= 0.5 <= overlapping.interval.high
    assert overlapping.reading == "undecided"
    missing = head[("trex_timestep_triplet/naive_triplet", "trex_timestep_pair/pair")]
    assert missing.interval is None and missing.reading == "missing"
    assert missing.missing == "not run: trex_timestep_triplet/naive_triplet"
    # every two arms of one recipe, never across recipes
    pairs = {(c.x, c.y) for c in a.pairwise}
    assert len(pairs) == 10 + 1
    assert ("trex/trex_pair", "thesis/pair") not in pairs and (
        "thesis/pair",
        "thesis/naive_triplet",
    ) in pairs
    below = next(
        c for c in a.pairwise if (c.x, c.y) == ("trex/trex_pair", "trex_triplet/trex_triplet")
    )
    assert below.interval.point == 0.0 and below.reading == "y"


def test_without_a_ground_truth_control_nothing_is_normalised_or_invented() -> None:
    a = _answer(controls={"untrained": CONTROLS["untrained"]})
    assert a.iqm == {} and a.profiles == {}
    assert all(c.interval is None for c in a.headline + a.pairwise)
    assert a.headline[0].missing == "no normalisation: the ground_truth control is not run"
    worse = _answer(controls={**CONTROLS, "ground_truth": _control("ground_truth", -1.0)})
    assert "does not exceed the untrained control's" in worse.scales["mean_action"]
    text = "\n".join(render_question(TASK, a))
    assert "no scale" in text and "not computed" in text
    assert render_profiles(TASK, a).startswith(b"\x89PNG")  # a figure that says why


def test_the_rendered_answer_says_where_the_agents_are_too_few() -> None:
    a = ANSWER
    lines = render_question(TASK, a)
    text = "\n".join(lines)
    assert lines[1] == "### Does the ranking approach matter?"
    assert (
        "| trex | trex | trex_pair | T-REX's (true return) | bradley_terry | 5 | 0 of 5 | 0 of 5 |"
        in text
    )
    assert "| 0.95 | 0.80 | 0.90 | 0.50 | 0.85 | 0.40 |" in text  # NDCG, Spearman, Kendall
    assert (
        "| trex_timestep_triplet | naive_triplet | the thesis' (timestep) | plackett_luce "
        "| 3 of 5 run |" in text
    )
    assert "undecided: the interval contains 0.5; 5 and 5 agents are too few to decide" in text
    assert "trex_triplet/trex_triplet better (interval above 0.5)" in text
    assert "of 3 agents the mean of all 3; of 5 agents the mean of the middle 3" in text
    assert "Of the 4 comparisons of Triplet over Pair, 1 decided at 95 % and 2 undecided" in text
    assert "trex_timestep_triplet/naive_triplet (agents 3, 4)" in text
    assert render_profiles(TASK, a).startswith(b"\x89PNG")
    summary = json.dumps(a.to_dict(), allow_nan=False)  # JSON-safe: no NaN
    assert '"not_run": [3, 4]' in summary


def _tables(text: str) -> list[list[str]]:
    """The Markdown tables of ``text`` (its paragraphs that start with ``|``), as lines."""
    return [block.split("\n") for block in text.split("\n\n") if block.startswith("|")]


def test_the_answer_s_tables_are_written_byte_for_byte() -> None:
    # one recipe, one label rule: a pair arm, a triplet arm and an incomplete naive one;
    # without a ground-truth control no cell holds a bootstrap's number
    names = ("trex_timestep_pair", "trex_timestep_triplet")
    a = answer(
        arms([p for p in PLANS if p.name in names], [r for r in ROWS if r.setting in names]),
        {"untrained": CONTROLS["untrained"]},
        BEST_DEMO,
        [RankingRow("trex_timestep_pair", "pair", 5, 0.9, 0.5, 0.2, 0.95, 0.8, 0.85, 0.4)],
        BOOT,
        "mean_action",
    )
    none = "n/a | no normalisation: the ground_truth control is not run |"
    assert _tables("\n".join(render_question(TASK, a))) == [
        [
            "| recipe | setting | approach | labels | loss | agents | above best (mean action) "
            "| above best (sampled) | IQM mean action [95 % CI] | IQM sampled [95 % CI] "
            "| NDCG train | NDCG test | Spearman train | Spearman test | Kendall train "
            "| Kendall test |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
            "| trex | trex_timestep_pair | pair | the thesis' (timestep) | bradley_terry | 5 "
            "| 3 of 5 | 1 of 5 | no scale | no scale | 0.95 | 0.80 | 0.90 | 0.50 | 0.85 | 0.40 |",
            "| trex | trex_timestep_triplet | triplet | the thesis' (timestep) | plackett_luce "
            "| 5 | 2 of 5 | 1 of 5 | no scale | no scale | n/a | n/a | n/a | n/a | n/a | n/a |",
            "| trex | trex_timestep_triplet | naive_triplet | the thesis' (timestep) "
            "| plackett_luce | 3 of 5 run | 1 of 3 | 1 of 3 | no scale | no scale | n/a | n/a "
            "| n/a | n/a | n/a | n/a |",
        ],
        [
            "| recipe | labels | X | Y | P(X > Y) [95 % CI] | reading |",
            "|---|---|---|---|---|---|",
            "| trex | the thesis' (timestep) | trex_timestep_triplet/triplet "
            f"| trex_timestep_pair/pair | {none}",
            "| trex | the thesis' (timestep) | trex_timestep_triplet/naive_triplet "
            f"| trex_timestep_pair/pair | {none}",
        ],
        [
            "| recipe | X | Y | P(X > Y) [95 % CI] | reading |",
            "|---|---|---|---|---|",
            f"| trex | trex_timestep_pair/pair | trex_timestep_triplet/triplet | {none}",
            f"| trex | trex_timestep_pair/pair | trex_timestep_triplet/naive_triplet | {none}",
            "| trex | trex_timestep_triplet/triplet | trex_timestep_triplet/naive_triplet "
            f"| {none}",
        ],
    ]


# --------------------------------------------------------------------- the command


def test_the_command_names_settings_not_run(tmp_path: Path, params: Path) -> None:
    results = make_results(tmp_path)  # trex: 5 Pair agents, thesis: 2
    (results / TASK / "metrics" / "thesis" / "pair_1.json").unlink()  # one agent not yet run
    settings = declare(
        tmp_path,
        trex={"reward_net": {"approaches": ["pair"]}},
        thesis={"reward_net": {"approaches": ["pair"]}, "policy": {"agents": [0, 1]}},
        listwise={"reward_net": {"approaches": ["triplet"], "loss": "plackett_luce"}},
    )
    out = tmp_path / "out"
    result = _run(results, params, out, settings)
    assert result.exit_code == 0, result.output
    section = (out / "section.md").read_text()
    assert "- listwise: not run; no verdict" in section
    assert (
        "- thesis: not run completely (1 of 2 agents; missing thesis/pair_1); no verdict" in section
    )
    # listwise is trex's recipe (it differs in approaches and loss only): its arm comes first
    assert "without statistics: listwise/triplet (all 5 agents); thesis/pair (agents 1)." in section
    assert "| trex | trex/pair | listwise/triplet | n/a | not run: listwise/triplet |" in section
    summary = json.loads((out / "summary.json").read_text())
    assert summary["verdicts"]["listwise"]["passed"] is None
    assert summary["goal_passed"] is True  # trex ran completely
    arms_ = {f"{a['setting']}/{a['approach']}": a for a in summary["question"]["arms"]}
    assert arms_["listwise/triplet"]["iqm"] == {} and arms_["listwise/triplet"]["not_run"] == [
        0,
        1,
        2,
        3,
        4,
    ]
    assert set(arms_["trex/pair"]["iqm"]) == {"mean_action", "sampled"}
    assert (out / "profiles.png").read_bytes().startswith(b"\x89PNG")


@pytest.mark.parametrize(
    ("statistics", "named"),
    [
        ({"bootstrap_reps": 0}, "statistics.bootstrap_reps"),
        ({"confidence": 1.0}, "statistics.confidence"),
        ({"confidence": 0.0}, "statistics.confidence"),
        ({"confidence": -0.5}, "statistics.confidence"),
        ({"seed": -1}, "statistics.seed"),
        ({"profile_points": 1}, "statistics.profile_points"),
        ({"bootstrap_reps": "many"}, "statistics.bootstrap_reps"),
    ],
)
def test_statistics_out_of_range_exit_2_naming_the_key(
    tmp_path: Path, statistics: dict, named: str
) -> None:
    from test_calibration_report import N_TRAIN, STATISTICS

    bad = _params_file(
        tmp_path / "bad.yaml",
        {"data": {"n_train": N_TRAIN}, "statistics": {**STATISTICS, **statistics}},
    )
    out = tmp_path / "out"
    cli_one_line_exit_2(_run(make_results(tmp_path), bad, out), named)
    assert not out.exists()
    cli_one_line_exit_2(runner.invoke(app, ["params", "--base", str(bad)]), named)


def test_bad_declarations_exit_2_naming_what_is_wrong(tmp_path: Path, params: Path) -> None:
    results = make_results(tmp_path)
    out = tmp_path / "out"
    without = _params_file(tmp_path / "plain.yaml", {"data": {"n_train": 4}})
    cli_one_line_exit_2(_run(results, without, out), "statistics: required by calibration-report")
    trex = declare(tmp_path, trex={"reward_net": {"approaches": ["pair"]}})
    thesis = declare(
        tmp_path, thesis={"reward_net": {"approaches": ["pair"]}, "policy": {"agents": [0, 1]}}
    )
    cases = [
        (["--setting", "trex"], "--setting: expected NAME=PARAMS"),
        (["--setting", "control=x.yaml"], "--setting: expected NAME=PARAMS"),
        ([*trex, *thesis, *trex], "--setting: setting 'trex' is declared twice"),
        ([*thesis], "results of a setting not declared"),  # trex's results are there
        ([*trex, "--setting", f"thesis={tmp_path / 'none.yaml'}"], "none.yaml"),
        (
            [
                *trex,
                *declare(
                    tmp_path,
                    thesis={"reward_net": {"approaches": ["triplet"], "loss": "bradley_terry"}},
                ),
            ],
            "reward_net.loss: 'bradley_terry' takes",
        ),
        (
            [*trex, *declare(tmp_path, thesis={"reward_net": {"approaches": ["quadruplet"]}})],
            "reward_net.approaches: unknown approach",
        ),
        (
            [
                *trex,
                *declare(
                    tmp_path,
                    thesis={"reward_net": {"approaches": ["pair"]}, "policy": {"agents": [0]}},
                ),
            ],
            "not an agent of setting 'thesis'",  # pair_1.json is there
        ),
    ]
    for settings, named in cases:
        cli_one_line_exit_2(_run(results, params, out, settings), named)
        assert not out.exists()
    (results / TASK / "ranking").mkdir()
    (results / TASK / "ranking" / "other.json").write_text("{}")
    cli_one_line_exit_2(
        _run(results, params, out, [*trex, *thesis]), "ranking of a setting not declared"
    )


def test_the_switch_study_reads_the_demonstrations_and_controls_of_another_directory(
    tmp_path: Path, params: Path
) -> None:
    calibration = make_results(tmp_path / "calibration") / TASK
    study = make_results(tmp_path / "study") / TASK
    for name in ("demonstrations.json", "control"):
        path = study / "metrics" / name
        path.unlink() if path.is_file() else [p.unlink() for p in path.iterdir()]
    (study / "metrics" / "control").rmdir()
    out = tmp_path / "out"
    settings = declare(
        tmp_path,
        trex={"reward_net": {"approaches": ["pair"]}},
        thesis={"reward_net": {"approaches": ["pair"]}, "policy": {"agents": [0, 1]}},
    )
    result = _run(study.parent, params, out, [*settings, "--references", str(calibration)])
    assert result.exit_code == 0, result.output
    assert "true return best 40.00" in (out / "section.md").read_text()
    cli_one_line_exit_2(
        _run(study.parent, params, tmp_path / "o2", settings), "demonstrations.json"
    )
    assert np.isfinite(
        json.loads((out / "summary.json").read_text())["question"]["best_training_demonstration"]
    )
