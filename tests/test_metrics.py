"""NDCG (eqs. 2.25a-2.27a, section 5.1), the random baseline and correlations (5.3)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.stats
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from sklearn.metrics import ndcg_score

from snake_trex.evaluation.metrics import (
    best_ndcg,
    kendall,
    ndcg,
    ndcg_of_returns,
    pearson,
    random_ndcg,
    random_ndcg_samples,
    random_ndcg_summary,
    ranking_from_returns,
    spearman,
    worst_ndcg,
)
from snake_trex.testing.strategies import finite_floats, scores_and_relevance


def _printed(column: str) -> dict[int, float]:
    """The thesis' value of ``column`` for N = 200 (table 5.1) and N = 100 (table 5.2)."""
    from pathlib import Path

    from snake_trex.report.tables import read_table_csv

    paper = Path(__file__).resolve().parents[1] / "paper_tables"
    out = {}
    for name in ("table_5_1", "table_5_2"):
        table = read_table_csv(paper / f"{name}.csv")
        row = dict(zip(table.columns, dict(table.rows)["Mean"], strict=True))
        out[int(row["Number of trajectories"])] = float(row[column])
    return out


THESIS_WORST = _printed("Worst")  # read from paper_tables/, the only home of thesis numbers
THESIS_RANDOM = _printed("Random")


@pytest.mark.parametrize("n", [200, 100])
def test_thesis_best_and_worst_columns(n: int) -> None:
    assert best_ndcg(n) == pytest.approx(1.0)
    assert round(worst_ndcg(n), 4) == THESIS_WORST[n]


def test_worst_value_by_hand_for_three() -> None:
    # Reversed ranking of 3: positions hold relevances 0, 1, 2.
    d = 1 / np.log2([2, 3, 4])
    expected = (0 * d[0] + 1 * d[1] + 2 * d[2]) / (2 * d[0] + 1 * d[1] + 0 * d[2])
    assert worst_ndcg(3) == pytest.approx(expected)
    assert ndcg_of_returns([3.0, 2.0, 1.0]) == pytest.approx(expected)


@pytest.mark.parametrize("n", [200, 100])
def test_random_baseline_distribution_contains_thesis_random_column(n: int) -> None:
    summary = random_ndcg_summary(n, 20_000, np.random.default_rng(0))
    assert summary.quantile_levels == (0.005, 0.995)
    assert worst_ndcg(n) < summary.quantiles[0] < summary.mean < summary.quantiles[1] < 1.0
    assert summary.contains(THESIS_RANDOM[n])


def test_random_baseline_is_seeded() -> None:
    a = random_ndcg_samples(50, 100, np.random.default_rng(7))
    b = random_ndcg_samples(50, 100, np.random.default_rng(7))
    assert np.array_equal(a, b)
    draw = random_ndcg(50, np.random.default_rng(7))
    assert draw == a[0]
    # Each sample is the NDCG of an actual random ranking: positions 1..n holding a
    # random permutation of the relevances 0..n-1.
    perm = np.random.default_rng(1).permuted(np.arange(50.0)[None, :], axis=1)[0]
    by_position = ndcg(-np.arange(50.0), perm)
    assert random_ndcg_samples(50, 1, np.random.default_rng(1))[0] == pytest.approx(by_position)
    assert np.all((a >= worst_ndcg(50)) & (a <= 1.0))


@given(scores_and_relevance())
def test_ndcg_lies_in_unit_interval(data: tuple[np.ndarray, np.ndarray]) -> None:
    scores, relevance = data
    value = ndcg(scores, relevance)
    assert 0.0 <= value <= 1.0 + 1e-12


@given(st.integers(2, 300))
def test_perfect_and_reversed_orders(n: int) -> None:
    idx = np.arange(n, dtype=float)
    assert ndcg_of_returns(idx) == pytest.approx(1.0)
    assert ndcg_of_returns(-idx) == pytest.approx(worst_ndcg(n))
    # The reversed order is the worst of all orders.
    perm = np.random.default_rng(n).permutation(n)
    assert ndcg_of_returns(perm) >= worst_ndcg(n) - 1e-12


@given(
    hnp.arrays(np.float64, st.integers(2, 80), elements=finite_floats(-50, 50), unique=True),
    st.sampled_from(["exp", "cube", "affine", "tanh", "rank"]),
)
def test_ndcg_invariant_to_strictly_increasing_transforms(returns: np.ndarray, kind: str) -> None:
    transforms = {
        "exp": lambda x: np.exp(x / 10.0),
        "cube": lambda x: x**3,
        "affine": lambda x: 3.0 * x - 7.0,
        "tanh": lambda x: np.tanh(x / 100.0),
        "rank": ranking_from_returns,
    }
    transformed = transforms[kind](returns)
    if np.unique(transformed).size < returns.size:
        return  # float rounding merged two values; not strictly increasing any more
    assert ndcg_of_returns(transformed) == pytest.approx(ndcg_of_returns(returns), abs=1e-12)


@given(scores_and_relevance(min_size=2))
def test_ndcg_matches_sklearn(data: tuple[np.ndarray, np.ndarray]) -> None:
    scores, relevance = data
    expected = ndcg_score(relevance[None, :], scores[None, :])
    assert ndcg(scores, relevance) == pytest.approx(expected, abs=1e-10)


def test_ndcg_matches_sklearn_on_random_returns() -> None:
    rng = np.random.default_rng(0)
    for n in (2, 10, 100, 200):
        returns = rng.normal(size=n)
        expected = ndcg_score(np.arange(n)[None, :], returns[None, :])
        assert ndcg_of_returns(returns) == pytest.approx(expected, abs=1e-12)


def test_ranking_from_returns_is_phi_of_eq_5_4a() -> None:
    assert ranking_from_returns([0.3, -2.0, 5.0, 1.0]).tolist() == [1.0, 0.0, 3.0, 2.0]
    # Ties share their mean rank, so constant predictions carry no order.
    assert ranking_from_returns([1.0, 1.0, 0.0]).tolist() == [1.5, 1.5, 0.0]


def test_constant_predictions_score_the_random_mean_not_perfect() -> None:
    n = 100
    constant = ndcg_of_returns(np.zeros(n))
    mean = random_ndcg_summary(n, 20_000, np.random.default_rng(0)).mean
    assert constant == pytest.approx(mean, abs=2e-3)
    assert constant < 0.9


def test_ndcg_input_validation() -> None:
    with pytest.raises(ValueError, match="shape"):
        ndcg([1.0, 2.0], [1.0])
    with pytest.raises(ValueError, match="non-negative"):
        ndcg([1.0, 2.0], [-1.0, 2.0])
    with pytest.raises(ValueError, match="every relevance is 0"):
        ndcg([1.0, 2.0], [0.0, 0.0])
    with pytest.raises(ValueError, match="non-finite"):
        ndcg([np.nan, 2.0], [0.0, 1.0])


@given(
    st.integers(3, 60).flatmap(
        lambda n: st.tuples(
            hnp.arrays(np.float64, n, elements=finite_floats(-100, 100)),
            hnp.arrays(np.float64, n, elements=finite_floats(-100, 100)),
        )
    )
)
def test_correlations_match_scipy(xy: tuple[np.ndarray, np.ndarray]) -> None:
    x, y = xy
    if np.ptp(x) < 1e-6 or np.ptp(y) < 1e-6:
        return  # (near-)constant: undefined, scipy warns
    assert pearson(x, y) == pytest.approx(scipy.stats.pearsonr(x, y).statistic, abs=1e-9)
    assert spearman(x, y) == pytest.approx(scipy.stats.spearmanr(x, y).statistic, abs=1e-9)


def test_correlations_on_random_and_tied_inputs() -> None:
    rng = np.random.default_rng(1)
    x = rng.normal(size=200)
    y = 0.5 * x + rng.normal(size=200)
    assert pearson(x, y) == pytest.approx(scipy.stats.pearsonr(x, y).statistic, abs=1e-12)
    assert spearman(x, y) == pytest.approx(scipy.stats.spearmanr(x, y).statistic, abs=1e-12)
    xt, yt = np.round(x), np.round(y)
    assert spearman(xt, yt) == pytest.approx(scipy.stats.spearmanr(xt, yt).statistic, abs=1e-12)
    assert np.isnan(pearson(np.ones(5), np.arange(5.0)))
    assert pearson(x, 2 * x + 1) == pytest.approx(1.0)
    assert spearman(x, np.exp(x)) == pytest.approx(1.0)


def _kendall_by_pairs(x: np.ndarray, y: np.ndarray) -> float:
    """τ_b written out: (concordant - discordant) / sqrt(pairs untied in x * untied in y)."""
    n = x.size
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    sx = np.array([np.sign(x[i] - x[j]) for i, j in pairs])
    sy = np.array([np.sign(y[i] - y[j]) for i, j in pairs])
    return float((sx * sy).sum() / np.sqrt(np.count_nonzero(sx) * np.count_nonzero(sy)))


@given(
    st.integers(2, 25).flatmap(
        lambda n: st.tuples(
            hnp.arrays(np.float64, n, elements=st.integers(-5, 5).map(float)),
            hnp.arrays(np.float64, n, elements=finite_floats(-100, 100)),
        )
    )
)
def test_kendall_is_tau_b_of_the_pairs(xy: tuple[np.ndarray, np.ndarray]) -> None:
    x, y = xy  # x with many ties
    if np.ptp(x) == 0 or np.ptp(y) == 0:
        assert np.isnan(kendall(x, y))
        return
    assert kendall(x, y) == pytest.approx(_kendall_by_pairs(x, y), abs=1e-12)
    assert kendall(x, y) == pytest.approx(kendall(y, x), abs=1e-12)
    z = np.cbrt(y)  # a monotone map; it may merge floats within rounding of each other
    if np.unique(z).size == np.unique(y).size:
        assert kendall(x, z) == pytest.approx(kendall(x, y), abs=1e-12)  # ranks only


def test_kendall_examples() -> None:
    assert kendall([1, 2, 3, 4], [10, 20, 30, 40]) == pytest.approx(1.0)
    assert kendall([1, 2, 3, 4], [4, 3, 2, 1]) == pytest.approx(-1.0)
    assert kendall([1, 2, 3], [1, 3, 2]) == pytest.approx(1 / 3)  # 2 concordant, 1 discordant
    with pytest.raises(ValueError, match="equal length"):
        kendall([1.0, 2.0], [1.0])


def test_ranking_scores_of_a_perfect_and_a_reversed_net() -> None:
    from snake_trex.evaluation import metrics
    from snake_trex.evaluation.ranking import random_reference, ranking_scores

    true_train, true_test = np.arange(10.0), np.arange(5.0)
    perfect = ranking_scores(true_train * 2, true_test + 1, true_train, true_test)
    assert perfect["ndcg_train"] == pytest.approx(metrics.best_ndcg(10))
    assert perfect["pearson_train"] == pytest.approx(1.0)
    assert perfect["spearman_test"] == pytest.approx(1.0)
    assert perfect["kendall_train"] == pytest.approx(1.0) == perfect["kendall_test"]
    reversed_ = ranking_scores(-true_train, -true_test, true_train, true_test)
    assert reversed_["ndcg_train"] == pytest.approx(metrics.worst_ndcg(10))
    assert reversed_["spearman_train"] == pytest.approx(-1.0)
    assert reversed_["kendall_test"] == pytest.approx(-1.0)
    assert len(reversed_["predicted_returns"]) == 15
    ref = random_reference(10, 200, seed=0)
    assert ref["worst"] < ref["random_mean"] < ref["best"]
    assert ref == random_reference(10, 200, seed=0)
