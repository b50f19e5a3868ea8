"""Agents' statistics as the field reports them (rliable): normalised scores, IQM with
stratified bootstrap intervals, probability of improvement, performance profiles."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from snake_trex.evaluation.intervals import (
    Interval,
    check_settings,
    iqm,
    iqm_intervals,
    normalised_scores,
    pairwise_improvement,
    performance_profiles,
    probability_of_improvement,
)
from snake_trex.testing.strategies import finite_floats

REPS = 100  # small: the tests check the bookkeeping, not the coverage

agent_scores = hnp.arrays(np.float64, st.integers(1, 7), elements=finite_floats(-10.0, 10.0))


def _scores(seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    return {"pair": rng.normal(0.2, 0.3, 5), "triplet": rng.normal(0.6, 0.3, 5)}


# ------------------------------------------------------------------ normalised scores


@given(
    returns=hnp.arrays(np.float64, st.integers(1, 6), elements=finite_floats()),
    untrained=finite_floats(),
    span=finite_floats(1e-3, 1e3),
)
def test_normalised_scores_put_the_controls_at_zero_and_one(
    returns: np.ndarray, untrained: float, span: float
) -> None:
    ground_truth = untrained + span
    scores = normalised_scores(returns, untrained, ground_truth)
    assert normalised_scores([untrained, ground_truth], untrained, ground_truth).tolist() == [
        0.0,
        1.0,
    ]
    assert np.allclose(scores * (ground_truth - untrained) + untrained, returns, atol=1e-6)
    order = np.argsort(returns, kind="stable")
    assert np.all(np.diff(scores[order]) >= 0)  # an affine map that keeps the order


def test_normalised_scores_refuse_no_scale_and_non_finite_inputs() -> None:
    with pytest.raises(ValueError, match=r"^ground_truth: .* does not exceed"):
        normalised_scores([1.0], untrained=5.0, ground_truth=5.0)
    with pytest.raises(ValueError, match=r"^ground_truth:"):
        normalised_scores([1.0], untrained=5.0, ground_truth=2.0)
    with pytest.raises(ValueError, match=r"^returns: must be finite"):
        normalised_scores([np.nan], 0.0, 1.0)
    with pytest.raises(ValueError, match="controls must be finite"):
        normalised_scores([1.0], 0.0, np.inf)


# ------------------------------------------------------------------ IQM and its interval


def test_iqm_of_five_agents_is_the_mean_of_the_middle_three() -> None:
    assert iqm([10.0, -50.0, 1.0, 2.0, 3.0]) == pytest.approx(2.0)
    assert iqm(np.arange(8.0)) == pytest.approx(3.5)  # middle four of eight


@settings(deadline=None, max_examples=10)
@given(scores=agent_scores, seed=st.integers(0, 2**32 - 1))
def test_iqm_interval_holds_the_point_and_lies_within_the_scores(
    scores: np.ndarray, seed: int
) -> None:
    (result,) = iqm_intervals({"a": scores}, REPS, 0.95, seed).values()
    assert result.point == pytest.approx(scipy.stats.trim_mean(scores, 0.25))
    assert scores.min() - 1e-9 <= result.low <= result.high <= scores.max() + 1e-9
    if np.ptp(scores) == 0:
        assert result.low == result.high == result.point


def test_iqm_intervals_are_seeded_reproducible_and_leave_the_global_generator_alone() -> None:
    scores = _scores()
    np.random.seed(123)
    before = np.random.get_state()[1].copy()
    first = iqm_intervals(scores, REPS, 0.95, seed=7)
    assert np.array_equal(np.random.get_state()[1], before)  # the caller's stream is kept
    np.random.seed(99)  # another global state: the same numbers
    assert iqm_intervals(scores, REPS, 0.95, seed=7) == first
    other = iqm_intervals(scores, REPS, 0.95, seed=8)
    assert other != first
    assert other["pair"].point == first["pair"].point  # the point is no bootstrap
    # an approach's interval does not depend on the others in the mapping
    assert (
        iqm_intervals({"triplet": scores["triplet"]}, REPS, 0.95, 7)["triplet"] == first["triplet"]
    )


def test_a_lower_confidence_gives_a_narrower_interval() -> None:
    scores = {"a": np.random.default_rng(3).normal(size=7)}
    wide = iqm_intervals(scores, 300, 0.95, seed=0)["a"]
    narrow = iqm_intervals(scores, 300, 0.5, seed=0)["a"]
    assert wide.low <= narrow.low <= narrow.high <= wide.high
    assert narrow.high - narrow.low < wide.high - wide.low


def test_the_bootstrap_is_stratified_by_task() -> None:
    # two tasks on very different scales: resampling runs within each task keeps one run of
    # each in every resample, so the IQM never collapses onto one task's values
    runs = np.column_stack([np.linspace(0.0, 0.1, 6), np.linspace(10.0, 10.1, 6)])
    result = iqm_intervals({"a": runs}, 200, 0.95, seed=0)["a"]
    assert 4.0 < result.low <= result.point <= result.high < 6.1


# ------------------------------------------------------------------ probability of improvement


def test_probability_of_improvement_examples() -> None:
    better, worse = np.array([5.0, 6.0, 7.0]), np.array([1.0, 2.0, 3.0])
    assert probability_of_improvement(better, worse, REPS, 0.95, 0) == Interval(1.0, 1.0, 1.0)
    assert probability_of_improvement(worse, better, REPS, 0.95, 0) == Interval(0.0, 0.0, 0.0)
    same = probability_of_improvement(better, better, REPS, 0.95, 0)
    assert same.point == 0.5
    # by hand: 3 of the 4 pairs (x, y) have x > y
    assert probability_of_improvement([1.0, 4.0], [0.0, 2.0], REPS, 0.95, 0).point == 0.75


@settings(deadline=None, max_examples=10)
@given(x=agent_scores, y=agent_scores, seed=st.integers(0, 2**32 - 1))
def test_probability_of_improvement_is_mann_whitney_and_complementary(
    x: np.ndarray, y: np.ndarray, seed: int
) -> None:
    reps = 20  # scipy's Mann-Whitney per resample is the slow part
    forward = probability_of_improvement(x, y, reps, 0.95, seed)
    backward = probability_of_improvement(y, x, reps, 0.95, seed)
    pairs = (x[:, None] > y[None, :]).mean() + 0.5 * (x[:, None] == y[None, :]).mean()
    assert forward.point == pytest.approx(pairs)
    assert forward.point + backward.point == pytest.approx(1.0)
    assert 0.0 <= forward.low <= forward.high <= 1.0
    assert forward == probability_of_improvement(x, y, reps, 0.95, seed)  # seeded


def test_pairwise_improvement_covers_every_pair_in_order() -> None:
    scores = {**_scores(), "naive_triplet": np.random.default_rng(5).normal(0.4, 0.3, 5)}
    result = pairwise_improvement(scores, REPS, 0.95, seed=1)
    assert list(result) == [
        ("pair", "triplet"),
        ("pair", "naive_triplet"),
        ("triplet", "naive_triplet"),
    ]
    assert result[("pair", "triplet")] == probability_of_improvement(
        scores["pair"], scores["triplet"], REPS, 0.95, 1
    )


# ------------------------------------------------------------------ performance profiles


def test_performance_profiles_are_fractions_above_tau() -> None:
    scores = _scores()
    taus = np.linspace(-0.5, 1.5, 9)
    profiles = performance_profiles(scores, taus, REPS, 0.95, seed=2)
    for name, profile in profiles.items():
        expected = [(scores[name] > t).mean() for t in taus]
        assert np.allclose(profile.fraction, expected)
        assert np.all(np.diff(profile.fraction) <= 0)  # never rises with τ
        assert np.all(
            (profile.low <= profile.fraction + 1e-12) & (profile.fraction <= profile.high + 1e-12)
        )
        assert np.all((profile.low >= 0) & (profile.high <= 1))
        assert np.array_equal(profile.taus, taus)
    again = performance_profiles(scores, taus, REPS, 0.95, seed=2)
    assert all(np.array_equal(again[n].low, profiles[n].low) for n in scores)


# ------------------------------------------------------------------ bad input


@pytest.mark.parametrize(
    ("reps", "confidence", "seed", "key"),
    [
        (0, 0.95, 0, "reps"),
        (-3, 0.95, 0, "reps"),
        (2.5, 0.95, 0, "reps"),
        (True, 0.95, 0, "reps"),
        (10, 0.0, 0, "confidence"),
        (10, 1.0, 0, "confidence"),
        (10, 1.5, 0, "confidence"),
        (10, float("nan"), 0, "confidence"),
        (10, "0.9", 0, "confidence"),
        (10, 0.95, -1, "seed"),
        (10, 0.95, 2**32, "seed"),
    ],
)
def test_settings_out_of_range_are_refused_by_name(
    reps: object, confidence: object, seed: object, key: str
) -> None:
    with pytest.raises(ValueError, match=rf"^{key}:"):
        check_settings(reps, confidence, seed)  # type: ignore[arg-type]
    scores = _scores()
    for call in (
        lambda: iqm_intervals(scores, reps, confidence, seed),  # type: ignore[arg-type]
        lambda: pairwise_improvement(scores, reps, confidence, seed),  # type: ignore[arg-type]
        lambda: probability_of_improvement([1.0], [0.0], reps, confidence, seed),  # type: ignore[arg-type]
        lambda: performance_profiles(scores, [0.0], reps, confidence, seed),  # type: ignore[arg-type]
    ):
        with pytest.raises(ValueError, match=rf"^{key}:"):
            call()


def test_bad_scores_and_thresholds_are_refused() -> None:
    with pytest.raises(ValueError, match="need at least one approach"):
        iqm_intervals({}, REPS, 0.95, 0)
    with pytest.raises(ValueError, match=r"^a: scores must be finite"):
        iqm_intervals({"a": [1.0, np.inf]}, REPS, 0.95, 0)
    with pytest.raises(ValueError, match=r"^a: scores must have shape"):
        iqm_intervals({"a": []}, REPS, 0.95, 0)
    with pytest.raises(ValueError, match="same tasks"):
        iqm_intervals({"a": np.zeros((3, 1)), "b": np.zeros((3, 2))}, REPS, 0.95, 0)
    with pytest.raises(ValueError, match="same tasks"):
        probability_of_improvement(np.zeros((3, 1)), np.zeros((3, 2)), REPS, 0.95, 0)
    with pytest.raises(ValueError, match=r"^taus: thresholds must increase"):
        performance_profiles(_scores(), [1.0, 0.0], REPS, 0.95, 0)
    with pytest.raises(ValueError, match=r"^taus:"):
        performance_profiles(_scores(), [], REPS, 0.95, 0)


def test_performance_profile_figure(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from snake_trex.report.figures import figure_performance_profiles

    taus = np.linspace(-0.5, 1.5, 21)
    profiles = performance_profiles(_scores(), taus, REPS, 0.95, seed=0)
    path = tmp_path / "figures" / "profile.png"
    figure_performance_profiles(profiles, path, "HalfCheetah-v5: normalised return")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(path.parent.glob(".*tmp*"))
    short = performance_profiles(_scores(), taus[:5], REPS, 0.95, seed=0)
    with pytest.raises(ValueError, match="same τ grid"):
        figure_performance_profiles({**profiles, "other": short["pair"]}, path, "x")
    with pytest.raises(ValueError, match="nothing to draw"):
        figure_performance_profiles({}, path, "x")
