"""Agents' scores as the field reports them (beyond the thesis): rliable's statistics.

Agarwal et al. (NeurIPS 2021, "Deep RL at the edge of the statistical precipice") and
their library ``rliable`` report few-run results as

* **normalised scores** ``(R - R_untrained) / (R_ground_truth - R_untrained)``: 0 is the
  untrained control, 1 the agent trained on the ground-truth reward
  (:func:`normalised_scores`);
* the **interquartile mean** (IQM, the mean of the middle 50 % of the runs' scores,
  ``scipy.stats.trim_mean(·, 0.25)``) with a **stratified bootstrap** confidence interval
  (runs resampled with replacement within each task; :func:`iqm_intervals`);
* the **probability of improvement** ``P(X > Y)`` of one approach over another, the
  Mann-Whitney U statistic over ``n_X · n_Y`` (ties counting 1/2), averaged over tasks,
  with its interval from resampling both approaches' runs independently
  (:func:`probability_of_improvement`, :func:`pairwise_improvement`);
* **performance profiles**: the fraction of runs whose score exceeds τ, for every τ of
  a grid, with pointwise intervals (:func:`performance_profiles`).

Scores are arrays of shape (runs,) for one task or (runs, tasks); here the runs are the
agents of an approach. Intervals are rliable's percentile bootstrap
(``get_interval_estimates``, ``method="percentile"``) with ``reps`` resamples at
``confidence`` coverage.

**Seeding.** rliable 1.2.0 draws its bootstrap indices with ``np.random.choice``, numpy's
*global* legacy generator, and ignores the ``random_state`` its functions take (arch, which
it builds on, would honour one, but rliable's ``update_indices`` overrides arch's draw);
``create_performance_profile`` takes none at all. So every function here takes an explicit
``seed``, seeds the global generator with it for the duration of each bootstrap and
restores the caller's state afterwards (:func:`_seeded`): the same inputs and seed give
the same numbers, whatever the global state was, and the caller's global stream is left
as it was. Each approach (or pair of approaches) is bootstrapped from the same seed, so
its interval does not depend on which other approaches are in the mapping.

Pure functions of their inputs; reading metrics files and writing tables is the report's.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

MAX_SEED = 2**32 - 1
"""Largest seed ``np.random.seed`` takes."""


@dataclass(frozen=True)
class Interval:
    """A point estimate and its confidence interval ``[low, high]``."""

    point: float
    low: float
    high: float

    def to_dict(self) -> dict[str, float]:
        """JSON-friendly copy."""
        return {"point": self.point, "low": self.low, "high": self.high}


@dataclass(frozen=True)
class Profile:
    """A performance profile: the fraction of runs with a score above each τ, with
    pointwise interval bounds (all arrays of the length of ``taus``)."""

    taus: np.ndarray
    fraction: np.ndarray
    low: np.ndarray
    high: np.ndarray


def check_settings(reps: int, confidence: float, seed: int) -> None:
    """ValueError naming the setting unless ``reps >= 1``, ``0 < confidence < 1`` and
    ``0 <= seed < 2**32``."""
    if isinstance(reps, bool) or not isinstance(reps, int | np.integer) or reps < 1:
        raise ValueError(f"reps: bootstrap repetitions must be an integer >= 1, got {reps!r}")
    if isinstance(confidence, bool) or not isinstance(confidence, int | float | np.floating):
        raise ValueError(f"confidence: must be a number in (0, 1), got {confidence!r}")
    if not 0.0 < float(confidence) < 1.0:  # NaN fails too
        raise ValueError(f"confidence: must lie in (0, 1), got {confidence!r}")
    if (
        isinstance(seed, bool)
        or not isinstance(seed, int | np.integer)
        or not 0 <= seed <= MAX_SEED
    ):
        raise ValueError(f"seed: must be an integer in [0, 2**32 - 1], got {seed!r}")


def _scores(values: ArrayLike, name: str) -> np.ndarray:
    """(runs, tasks) float64 of (runs,) or (runs, tasks) finite scores, runs >= 1."""
    array = np.asarray(values, dtype=np.float64)
    if array.ndim == 1:
        array = array[:, None]
    if array.ndim != 2 or array.shape[0] < 1 or array.shape[1] < 1:
        raise ValueError(
            f"{name}: scores must have shape (runs,) or (runs, tasks), got {array.shape}"
        )
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name}: scores must be finite")
    return array


def _score_dict(scores: Mapping[str, ArrayLike]) -> dict[str, np.ndarray]:
    if not scores:
        raise ValueError("scores: need at least one approach")
    out = {str(name): _scores(values, str(name)) for name, values in scores.items()}
    tasks = {v.shape[1] for v in out.values()}
    if len(tasks) != 1:
        raise ValueError(
            f"scores: every approach needs the same tasks, got {sorted(tasks)} columns"
        )
    return out


@contextmanager
def _seeded(seed: int) -> Iterator[None]:
    """numpy's global generator seeded with ``seed`` inside, the caller's state after
    (rliable 1.2.0 bootstraps from the global generator; module docstring)."""
    state = np.random.get_state()
    np.random.seed(seed)
    try:
        yield
    finally:
        np.random.set_state(state)


def normalised_scores(returns: ArrayLike, untrained: float, ground_truth: float) -> np.ndarray:
    """``(R - untrained) / (ground_truth - untrained)`` of every return (float64, same shape):
    0 at the untrained control's return, 1 at the ground-truth control's.

    ValueError for non-finite inputs or ``ground_truth <= untrained`` (no scale: the
    ground-truth agent must beat the untrained one for the score to mean progress).
    """
    r = np.asarray(returns, dtype=np.float64)
    if not np.all(np.isfinite(r)):
        raise ValueError("returns: must be finite")
    if not (math.isfinite(untrained) and math.isfinite(ground_truth)):
        raise ValueError(f"controls must be finite, got {untrained} and {ground_truth}")
    if ground_truth <= untrained:
        raise ValueError(
            f"ground_truth: the ground-truth control's return {ground_truth} does not exceed "
            f"the untrained control's {untrained}; no normalisation"
        )
    return (r - untrained) / (ground_truth - untrained)


def iqm(scores: ArrayLike) -> float:
    """Interquartile mean of all runs' and tasks' scores (rliable's ``aggregate_iqm``)."""
    from rliable import metrics

    return float(metrics.aggregate_iqm(_scores(scores, "scores")))


def iqm_intervals(
    scores: Mapping[str, ArrayLike], reps: int, confidence: float, seed: int
) -> dict[str, Interval]:
    """IQM of every approach's scores with its stratified bootstrap interval (runs
    resampled within each task; rliable's ``get_interval_estimates``)."""
    check_settings(reps, confidence, seed)
    from rliable import library, metrics

    def statistic(x: np.ndarray) -> np.ndarray:
        return np.array([metrics.aggregate_iqm(x)])

    out = {}
    for name, values in _score_dict(scores).items():
        with _seeded(seed):
            points, intervals = library.get_interval_estimates(
                {name: values},
                statistic,
                method="percentile",
                reps=int(reps),
                confidence_interval_size=float(confidence),
            )
        out[name] = Interval(
            float(points[name][0]), float(intervals[name][0, 0]), float(intervals[name][1, 0])
        )
    return out


def probability_of_improvement(
    x: ArrayLike, y: ArrayLike, reps: int, confidence: float, seed: int
) -> Interval:
    """``P(X > Y)`` of approach X's scores over Y's (rliable's
    ``probability_of_improvement``: Mann-Whitney U / (n_X n_Y) per task, averaged) with
    its bootstrap interval (both approaches' runs resampled independently, within each
    task). ``P(X > Y) + P(Y > X) = 1``."""
    check_settings(reps, confidence, seed)
    from rliable import library, metrics

    a, b = _scores(x, "x"), _scores(y, "y")
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"x and y need the same tasks, got {a.shape[1]} and {b.shape[1]}")

    def statistic(sx: np.ndarray, sy: np.ndarray) -> np.ndarray:
        return np.array([metrics.probability_of_improvement(sx, sy)])

    with _seeded(seed):
        points, intervals = library.get_interval_estimates(
            {"x_over_y": [a, b]},
            statistic,
            method="percentile",
            reps=int(reps),
            confidence_interval_size=float(confidence),
        )
    ci = intervals["x_over_y"]
    return Interval(float(points["x_over_y"][0]), float(ci[0, 0]), float(ci[1, 0]))


def pairwise_improvement(
    scores: Mapping[str, ArrayLike], reps: int, confidence: float, seed: int
) -> dict[tuple[str, str], Interval]:
    """:func:`probability_of_improvement` of every approach over each later one in
    ``scores``' order, keyed ``(X, Y)`` for ``P(X > Y)`` (the reverse is ``1 - P``)."""
    check_settings(reps, confidence, seed)
    data = _score_dict(scores)
    names = list(data)
    return {
        (a, b): probability_of_improvement(data[a], data[b], reps, confidence, seed)
        for i, a in enumerate(names)
        for b in names[i + 1 :]
    }


def performance_profiles(
    scores: Mapping[str, ArrayLike],
    taus: Sequence[float] | np.ndarray,
    reps: int,
    confidence: float,
    seed: int,
) -> dict[str, Profile]:
    """Every approach's score distribution: the fraction of its runs (over all tasks) with
    a score above each τ of ``taus``, with stratified bootstrap bounds (rliable's
    ``create_performance_profile``)."""
    check_settings(reps, confidence, seed)
    grid = np.asarray(taus, dtype=np.float64)
    if grid.ndim != 1 or grid.size < 1 or not np.all(np.isfinite(grid)):
        raise ValueError(f"taus: need a non-empty vector of finite thresholds, got {grid.shape}")
    if np.any(np.diff(grid) <= 0):
        raise ValueError("taus: thresholds must increase")
    from rliable import library

    out = {}
    for name, values in _score_dict(scores).items():
        with _seeded(seed):
            profiles, cis = library.create_performance_profile(
                {name: values},
                grid,
                method="percentile",
                reps=int(reps),
                confidence_interval_size=float(confidence),
            )
        out[name] = Profile(
            taus=grid.copy(),
            fraction=np.asarray(profiles[name], dtype=np.float64),
            low=np.asarray(cis[name][0], dtype=np.float64),
            high=np.asarray(cis[name][1], dtype=np.float64),
        )
    return out
