"""Ranking and correlation metrics (sections 2.3.3, 5.1 and 5.3; Kendall's τ beyond them).

NDCG (eqs. 2.25a-2.27a) with linear gain and a ``log2(i + 1)`` discount, positions
``i = 1..p`` and ``p`` the whole list::

    DCG_p  = Σ_{i=1..p} rel_i / log2(i + 1)          (eq. 2.26a)
    NDCG_p = DCG_p / DCG*_p                          (eq. 2.27a)

where ``rel_i`` is the relevance of the item the *scores* put at position i (highest
score first) and ``DCG*`` is the DCG of the items sorted by relevance.

Section 5.1 scores a network's ranking of N trajectories: the predicted returns ĝ
are turned into ranks Φ̂ = φ(ĝ) (0 for the lowest, N-1 for the highest, eq. 5.4a)
and the relevance of trajectory i is its checkpoint index, Φ* = [0, ..., N-1]
(eq. 5.1a).  Putting the items in Φ̂ order and gaining their true index reproduces
the thesis' "Worst" column (tables 5.1 / 5.2, in ``paper_tables/``) to the printed
digits (tested); relevances 1..N instead would give 0.7234 / 0.6914, which do not.

Ties in the scores are averaged, as in ``sklearn.metrics.ndcg_score``: a group of
tied items shares the mean relevance of the group over the positions it occupies, i.e.
the expected DCG over random tie-breaks.  A network that predicts the same return for
every trajectory therefore scores the random baseline's mean, not a perfect 1.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


def _vector(values: ArrayLike, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=np.float64)
    if array.ndim != 1:
        raise ValueError(f"{name} must be one-dimensional, got shape {array.shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} contains non-finite values")
    return array


def discounts(n: int) -> np.ndarray:
    """``1 / log2(i + 1)`` for positions i = 1..n (eq. 2.26a)."""
    return 1.0 / np.log2(np.arange(2, n + 2, dtype=np.float64))


def dcg(scores: ArrayLike, relevance: ArrayLike) -> float:
    """DCG_p of eq. 2.26a with p = the whole list and ties in ``scores`` averaged."""
    s = _vector(scores, "scores")
    rel = _vector(relevance, "relevance")
    if s.shape != rel.shape:
        raise ValueError(f"scores and relevance differ in shape: {s.shape} vs {rel.shape}")
    if s.size == 0:
        raise ValueError("cannot score an empty list")
    order = np.argsort(-s, kind="stable")
    s_sorted, rel_sorted = s[order], rel[order]
    # Group tied scores: every position of a group gains the group's mean relevance.
    starts = np.flatnonzero(np.r_[True, s_sorted[1:] != s_sorted[:-1]])
    sums = np.add.reduceat(rel_sorted, starts)
    counts = np.diff(np.r_[starts, s.size])
    gains = np.repeat(sums / counts, counts)
    return float(gains @ discounts(s.size))


def ndcg(scores: ArrayLike, relevance: ArrayLike) -> float:
    """NDCG of eq. 2.27a: DCG of the ``scores`` order over the ideal DCG.

    Args:
        scores: predicted scores, higher means ranked earlier.
        relevance: non-negative relevance of each item (linear gain).

    Returns:
        A value in [0, 1]; 1 when the scores order the items by relevance.
    """
    rel = _vector(relevance, "relevance")
    if np.any(rel < 0):
        raise ValueError("relevance must be non-negative")
    ideal = dcg(rel, rel)
    if ideal == 0.0:
        raise ValueError("NDCG is undefined when every relevance is 0")
    return dcg(scores, rel) / ideal


def average_ranks(values: ArrayLike) -> np.ndarray:
    """0-based ranks, ties given the mean of the ranks they span (float64)."""
    v = _vector(values, "values")
    order = np.argsort(v, kind="stable")
    ranks = np.empty(v.size, dtype=np.float64)
    sorted_v = v[order]
    starts = np.flatnonzero(np.r_[True, sorted_v[1:] != sorted_v[:-1]])
    counts = np.diff(np.r_[starts, v.size])
    mean_rank = starts + (counts - 1) / 2.0
    ranks[order] = np.repeat(mean_rank, counts)
    return ranks


def ranking_from_returns(returns: ArrayLike) -> np.ndarray:
    """φ of eq. 5.4a: rank 0 for the lowest predicted return, N-1 for the highest.

    Returns float64 ranks; for distinct returns they are exactly the integers
    0..N-1 (Φ̂ of section 5.1).  Tied returns share their mean rank, so ties carry no
    hidden order (see the module docstring).
    """
    return average_ranks(returns)


def ndcg_of_returns(returns: ArrayLike) -> float:
    """Section 5.1: NDCG of Φ̂ = φ(ĝ) against Φ* = [0, ..., N-1].

    ``returns[i]`` is the predicted return of the trajectory with checkpoint index i
    (trajectories in checkpoint order).
    """
    phi_hat = ranking_from_returns(returns)
    return ndcg(phi_hat, np.arange(phi_hat.size, dtype=np.float64))


def best_ndcg(n: int) -> float:
    """NDCG of the perfect ranking (the thesis' "Best" column): 1."""
    return ndcg_of_returns(np.arange(n, dtype=np.float64))


def worst_ndcg(n: int) -> float:
    """NDCG of the reversed ranking (the thesis' "Worst" column of tables 5.1 / 5.2)."""
    if n < 2:
        raise ValueError("need n >= 2 for a non-trivial ranking")
    return ndcg_of_returns(np.arange(n, 0, -1, dtype=np.float64))


def random_ndcg_samples(n: int, n_permutations: int, rng: np.random.Generator) -> np.ndarray:
    """NDCG of ``n_permutations`` uniformly random rankings of n trajectories (float64)."""
    if n < 2:
        raise ValueError("need n >= 2 for a non-trivial ranking")
    if n_permutations < 1:
        raise ValueError(f"n_permutations must be >= 1, got {n_permutations}")
    relevance = np.arange(n, dtype=np.float64)
    weights = discounts(n)
    ideal = float(relevance[::-1] @ weights)
    # A random ranking puts a uniformly random permutation of the relevances in the
    # positions; DCG is then that permutation dotted with the discounts.  Drawn in
    # chunks to bound memory; the chunking does not change the stream of draws.
    out = np.empty(n_permutations, dtype=np.float64)
    chunk = max(1, 2_000_000 // n)
    for start in range(0, n_permutations, chunk):
        rows = min(chunk, n_permutations - start)
        perms = rng.permuted(np.tile(relevance, (rows, 1)), axis=1)
        out[start : start + rows] = perms @ weights / ideal
    return out


def random_ndcg(n: int, rng: np.random.Generator) -> float:
    """One seeded draw of the random baseline: NDCG of one random ranking of n."""
    return float(random_ndcg_samples(n, 1, rng)[0])


@dataclass(frozen=True)
class RandomNdcgSummary:
    """Distribution of the random baseline's NDCG for lists of length n."""

    n: int
    n_permutations: int
    mean: float
    std: float
    quantile_levels: tuple[float, ...]
    quantiles: tuple[float, ...]

    def contains(self, value: float) -> bool:
        """Is ``value`` between the lowest and the highest reported quantile?"""
        return self.quantiles[0] <= value <= self.quantiles[-1]


def random_ndcg_summary(
    n: int,
    n_permutations: int,
    rng: np.random.Generator,
    quantiles: Sequence[float] = (0.005, 0.995),
) -> RandomNdcgSummary:
    """Mean, standard deviation and quantiles of :func:`random_ndcg_samples`."""
    levels = tuple(float(q) for q in quantiles)
    if any(not 0.0 <= q <= 1.0 for q in levels):
        raise ValueError(f"quantiles must lie in [0, 1], got {levels}")
    samples = random_ndcg_samples(n, n_permutations, rng)
    return RandomNdcgSummary(
        n=n,
        n_permutations=n_permutations,
        mean=float(samples.mean()),
        std=float(samples.std(ddof=1)) if n_permutations > 1 else 0.0,
        quantile_levels=levels,
        quantiles=tuple(float(v) for v in np.quantile(samples, levels)),
    )


def pearson(x: ArrayLike, y: ArrayLike) -> float:
    """Pearson correlation ρ_Pearson of two equally long vectors (section 5.3).

    NaN if either vector is constant (the coefficient is undefined).
    """
    a = _vector(x, "x")
    b = _vector(y, "y")
    if a.shape != b.shape or a.size < 2:
        raise ValueError(f"need two vectors of equal length >= 2, got {a.shape} and {b.shape}")
    a = a - a.mean()
    b = b - b.mean()
    denominator = np.sqrt((a @ a) * (b @ b))
    if denominator == 0.0:
        return float("nan")
    return float(np.clip((a @ b) / denominator, -1.0, 1.0))


def spearman(x: ArrayLike, y: ArrayLike) -> float:
    """Spearman rank correlation ρ_Spearman (section 5.3): Pearson of average ranks."""
    return pearson(average_ranks(x), average_ranks(y))


def kendall(x: ArrayLike, y: ArrayLike) -> float:
    """Kendall's rank correlation τ_b (beyond the thesis): (concordant - discordant pairs)
    over the geometric mean of the pairs untied in x and in y (``scipy.stats.kendalltau``).

    NaN if either vector is constant, as :func:`pearson`.
    """
    import scipy.stats

    a = _vector(x, "x")
    b = _vector(y, "y")
    if a.shape != b.shape or a.size < 2:
        raise ValueError(f"need two vectors of equal length >= 2, got {a.shape} and {b.shape}")
    if np.ptp(a) == 0.0 or np.ptp(b) == 0.0:
        return float("nan")
    return float(scipy.stats.kendalltau(a, b).statistic)
