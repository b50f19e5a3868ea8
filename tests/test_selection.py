"""Section 5's selection rule, measured (chapter 5's opening): the agents passing the 1 m
rule, the pass rate's Wilson score interval, the agents to train to print the thesis'
count, and the controls stage's page that reports them (``repro audit-controls``)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import merge_overrides, read_yaml
from snake_trex.evaluation.intervals import Interval
from snake_trex.evaluation.selection import (
    agents_to_train,
    pass_rates,
    passed,
    wilson_interval,
)

runner = CliRunner()

confidences = st.floats(0.5, 0.999)


@st.composite
def passes(draw: st.DrawFn, max_n: int = 200) -> tuple[int, int]:
    """(k, n): k of n agents passing, n >= 1."""
    n = draw(st.integers(1, max_n))
    return draw(st.integers(0, n)), n


# ------------------------------------------------------------------ the Wilson interval


@given(kn=passes(), confidence=confidences)
def test_the_interval_lies_in_0_1_and_contains_the_pass_rate(
    kn: tuple[int, int], confidence: float
) -> None:
    k, n = kn
    rate = wilson_interval(k, n, confidence)
    assert rate.point == k / n
    assert 0.0 <= rate.low <= rate.point <= rate.high <= 1.0
    assert (rate.low == 0.0) is (k == 0)  # a bound is exact only where the rate is
    assert (rate.high == 1.0) is (k == n)


@given(kn=passes(max_n=100), factor=st.integers(2, 10), confidence=confidences)
def test_the_interval_narrows_with_more_agents_at_the_same_rate(
    kn: tuple[int, int], factor: int, confidence: float
) -> None:
    k, n = kn
    few, many = (
        wilson_interval(k, n, confidence),
        wilson_interval(factor * k, factor * n, confidence),
    )
    assert many.point == pytest.approx(few.point)
    assert many.high - many.low < few.high - few.low


@given(kn=passes(), confidence=confidences, more=st.floats(0.0, 0.99))
def test_a_higher_confidence_widens_the_interval(
    kn: tuple[int, int], confidence: float, more: float
) -> None:
    k, n = kn
    higher = confidence + more * (1.0 - confidence)
    narrow, wide = wilson_interval(k, n, confidence), wilson_interval(k, n, higher)
    assert wide.low <= narrow.low + 1e-12 and wide.high >= narrow.high - 1e-12


@given(kn=passes(), confidence=confidences)
def test_one_more_passing_agent_moves_both_bounds_up(
    kn: tuple[int, int], confidence: float
) -> None:
    k, n = kn
    if k == n:
        return
    fewer, more = wilson_interval(k, n, confidence), wilson_interval(k + 1, n, confidence)
    assert more.low > fewer.low and more.high > fewer.high


def test_the_interval_matches_values_computed_by_hand() -> None:
    """At 95 %, z = 1.959964 (z² = 3.841459). With p = 0 the Wilson centre and half-width
    are both z²/2n / (1 + z²/n), so the interval is [0, z² / (n + z²)]; for 0 of 5 that is
    3.841459 / 8.841459 = 0.434482. By symmetry 5 of 5 gives [n / (n + z²), 1] =
    [5 / 8.841459, 1] = [0.565518, 1]. For 1 of 5 (p = 0.2): centre (0.2 + 0.384146) /
    1.768292 = 0.330344, half-width 1.959964 / 1.768292 · sqrt(0.032 + 0.038415) =
    1.108393 · 0.265358 = 0.294121, so [0.036224, 0.624465] (Brown, Cai & DasGupta 2001
    tabulate the same)."""
    assert wilson_interval(0, 5, 0.95) == Interval(0.0, 0.0, pytest.approx(0.434482, abs=1e-6))
    assert wilson_interval(5, 5, 0.95) == Interval(1.0, pytest.approx(0.565518, abs=1e-6), 1.0)
    one = wilson_interval(1, 5, 0.95)
    assert (one.low, one.high) == (
        pytest.approx(0.036224, abs=1e-6),
        pytest.approx(0.624465, abs=1e-6),
    )


@pytest.mark.parametrize(
    ("k", "n", "confidence", "match"),
    [
        (0, 5, 1.0, r"^confidence: must lie in \(0, 1\)"),
        (0, 5, 0.0, r"^confidence: must lie in \(0, 1\)"),
        (0, 5, math.nan, r"^confidence: must lie in \(0, 1\)"),
        (0, 5, True, r"^confidence: must be a number"),
        (6, 5, 0.95, r"need 0 <= k <= n"),
        (-1, 5, 0.95, r"need 0 <= k <= n"),
        (0, 0, 0.95, r"need 0 <= k <= n and n >= 1"),
        (1.0, 5, 0.95, r"^k: must be an integer"),
    ],
)
def test_the_interval_refuses_bad_input_by_name(k, n, confidence, match) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(ValueError, match=match):
        wilson_interval(k, n, confidence)


# ------------------------------------------------------------------ agents to train


@given(kn=passes(), printed=st.integers(1, 20), confidence=confidences)
def test_agents_to_train_are_printed_over_the_rate_with_the_bounds_swapped(
    kn: tuple[int, int], printed: int, confidence: float
) -> None:
    k, n = kn
    rate = wilson_interval(k, n, confidence)
    trials = agents_to_train(printed, rate)
    assert trials.low <= trials.point <= trials.high
    assert trials.low == pytest.approx(printed / rate.high)
    assert trials.point >= printed and trials.low >= printed  # never fewer than printed
    if k == 0:  # no pass yet: no finite number of agents is expected to give `printed`
        assert trials.point == math.inf and trials.high == math.inf
    else:
        assert trials.point == pytest.approx(printed * n / k)
        assert trials.high == pytest.approx(printed / rate.low)


@given(kn=passes(), printed=st.integers(1, 20), confidence=confidences)
def test_more_passing_agents_mean_fewer_to_train(
    kn: tuple[int, int], printed: int, confidence: float
) -> None:
    k, n = kn
    if k == n:
        return
    fewer = agents_to_train(printed, wilson_interval(k, n, confidence))
    more = agents_to_train(printed, wilson_interval(k + 1, n, confidence))
    assert more.point < fewer.point and more.low < fewer.low and more.high < fewer.high


@given(kn=passes(), printed=st.integers(1, 19), confidence=confidences)
def test_printing_more_agents_needs_more_to_train(
    kn: tuple[int, int], printed: int, confidence: float
) -> None:
    rate = wilson_interval(*kn, confidence)
    less, more = agents_to_train(printed, rate), agents_to_train(printed + 1, rate)
    assert more.point >= less.point and more.low > less.low and more.high >= less.high


def test_agents_to_train_refuse_bad_input() -> None:
    with pytest.raises(ValueError, match=r"^printed: must be an integer >= 1"):
        agents_to_train(0, Interval(0.5, 0.2, 0.8))
    with pytest.raises(ValueError, match=r"^rate: need 0 <= low <= point <= high <= 1"):
        agents_to_train(5, Interval(0.5, 0.6, 0.8))
    with pytest.raises(ValueError, match=r"^rate:"):
        agents_to_train(5, Interval(math.nan, 0.0, 1.0))


def test_pass_rates_count_the_rule_per_protocol_and_approach() -> None:
    distances = {
        "mean_action": {"pair": [1.0, 0.99, -3.0, 2.5, 0.0], "extra": [5.0, 5.0]},
        "sampled": {"pair": [0.0] * 5, "extra": [0.0, 1.0]},
    }
    assert passed(distances["mean_action"]["pair"], 1.0) == 2  # >= the threshold passes
    rates = pass_rates(distances, {"pair": 5}, min_distance=1.0, confidence=0.95)
    by = {(r.protocol, r.approach): r for r in rates}
    assert [(r.protocol, r.approach) for r in rates] == list(by)  # in the input's order
    pair = by["mean_action", "pair"]
    assert (pair.passed, pair.n, pair.printed) == (2, 5, 5)
    assert pair.to_train == agents_to_train(5, wilson_interval(2, 5, 0.95))
    assert pair.to_train.point == pytest.approx(12.5)
    # an approach the thesis' table does not print: its rate, no agents to train
    assert by["mean_action", "extra"].to_train is None
    assert by["mean_action", "extra"].printed is None
    assert by["sampled", "pair"].to_train.point == math.inf
    with pytest.raises(ValueError, match="no agents"):
        pass_rates({"sampled": {"pair": []}}, {"pair": 5}, 1.0, 0.95)
    with pytest.raises(ValueError, match="shows 0 agents"):
        pass_rates({"sampled": {"pair": [2.0]}}, {"pair": 0}, 1.0, 0.95)


# ------------------------------------------------------------------ the controls stage


def _summary(distance: float, power: float) -> dict:
    return {
        "distance_mean": distance,
        "distance_std": 0.1,
        "power_reward_mean": power,
        "power_reward_std": 1.0,
        "ground_truth_return_mean": 40.0,
        "ground_truth_return_std": 1.0,
    }


def _write_metrics(root: Path, agents: dict[str, dict[str, float]], kinds: list[str]) -> None:
    """evaluate-policy's JSON (the fields the controls audit reads) of every agent, with
    ``agents[name][protocol]`` its mean distance, and of every control."""
    (root / "policy").mkdir(parents=True)
    (root / "control").mkdir()
    for name, by_protocol in agents.items():
        protocols = {k: {"summary": _summary(d, 700.0)} for k, d in by_protocol.items()}
        (root / "policy" / f"{name}.json").write_text(json.dumps({"protocols": protocols}))
    for kind in kinds:
        protocols = {k: {"summary": _summary(0.0, 1000.0)} for k in ("mean_action", "sampled")}
        (root / "control" / f"{kind}.json").write_text(json.dumps({"protocols": protocols}))


def _params(tmp_path: Path, overrides: dict) -> Path:
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(merge_overrides(read_yaml(ROOT / "params.yaml"), overrides)))
    return path


def test_the_controls_page_measures_the_rule_on_synthetic_metrics(tmp_path: Path) -> None:
    # 3 agents per approach; pair: 2 pass with the mean action, 1 sampled; triplet: none
    distance = {
        "pair": [(1.5, 0.2), (1.0, 1.2), (0.3, 0.1)],
        "triplet": [(-1.0, -1.0)] * 3,
        "naive_triplet": [(3.0, 3.0)] * 3,
    }
    agents = {
        f"{approach}_{a}": {"mean_action": m, "sampled": s}
        for approach, values in distance.items()
        for a, (m, s) in enumerate(values)
    }
    params = _params(tmp_path, {"policy": {"agents": [0, 1, 2]}})
    kinds = read_yaml(params)["controls"]["kinds"]
    _write_metrics(tmp_path / "metrics", agents, kinds)
    out = tmp_path / "controls.md"
    result = runner.invoke(
        app,
        ["audit-controls", "--params", str(params), "--policy", str(tmp_path / "metrics/policy"),
         "--control", str(tmp_path / "metrics/control"), "--out", str(out)],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    page = out.read_text()
    # the verdict paragraph first, then the controls; the rule's section after the means
    assert page.index("## Summary") < page.index("## Controls") < page.index("## Section 5's")
    section = page.split("## Section 5's selection rule, measured", 1)[1]
    rows = {
        tuple(cells[:2]): cells[2:]
        for line in section.splitlines()
        if line.startswith("| ") and (cells := [c.strip() for c in line.strip("|").split("|")])
    }

    def expected(k: int, n: int) -> list[str]:
        rate = wilson_interval(k, n, 0.95)
        trials = agents_to_train(5, rate)  # table 5.4 prints g_0..g_4 for every approach
        high = "∞" if math.isinf(trials.high) else f"{trials.high:.1f}"
        point = "∞" if math.isinf(trials.point) else f"{trials.point:.1f}"
        return [str(k), str(n), f"{k / n:.3f}", f"{rate.low:.3f} .. {rate.high:.3f}", "5",
                point, f"{trials.low:.1f} .. {high}"]  # fmt: skip

    assert rows["pair", "mean_action"] == expected(2, 3)
    assert rows["pair", "sampled"] == expected(1, 3)
    assert rows["triplet", "mean_action"] == expected(0, 3)
    assert rows["triplet", "mean_action"][5] == "∞"
    assert rows["naive_triplet", "sampled"] == expected(3, 3)
    assert rows["naive_triplet", "sampled"][5] == "5.0"  # every agent passes: 5 / 1
    summary = page.split("## Summary", 1)[1].split("## Controls", 1)[0]
    assert "Section 5's rule (distance >= 1 m)" in summary
    assert "mean_action: pair 2 of 3, 7.5 (" in summary and "triplet 0 of 3, ∞ (" in summary
    assert "table 5.4's 5 passing agents (95 % interval" in summary
    # the results page quotes the whole verdict paragraph, the rule's line included
    from snake_trex.report.results_page import summary_line

    assert summary_line(page).endswith(summary.strip().splitlines()[-1])
    assert summary_line(page).startswith("Of the thesis' 6 printed agent means")


def test_a_confidence_outside_0_1_is_refused_by_name(tmp_path: Path) -> None:
    for bad in (0.0, 1.0, 1.5, -0.1, float("nan"), "0.95"):
        path = _params(tmp_path, {"selection": {"confidence": bad}})
        for command in (["params", "--base"], ["audit-controls", "--params"]):
            result = runner.invoke(app, [*command, str(path)])
            cli_one_line_exit_2(result, "selection.confidence")
    missing = read_yaml(ROOT / "params.yaml")
    del missing["selection"]
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(missing))
    result = runner.invoke(app, ["params", "--base", str(path)])
    cli_one_line_exit_2(result, "selection: required for task 'snake'")


def test_a_standard_task_takes_no_selection_section(tmp_path: Path) -> None:
    hopper = read_yaml(ROOT / "calibration" / "params" / "hopper_trex.yaml")
    path = tmp_path / "hopper.yaml"
    path.write_text(yaml.safe_dump({**hopper, "selection": {"confidence": 0.95}}))
    result = runner.invoke(app, ["params", "--base", str(path)])
    cli_one_line_exit_2(result, "selection: the snake's key; task 'Hopper-v5' has none")
