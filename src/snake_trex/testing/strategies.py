"""Hypothesis strategies for the preference-learning core (test dependency: hypothesis)."""

from __future__ import annotations

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from snake_trex.preference.trajectories import OBS_DIM, Trajectory

MAX_TIMESTEP = 10**9


def distinct_timesteps(k: int, max_value: int = MAX_TIMESTEP) -> st.SearchStrategy[list[int]]:
    """k distinct non-negative integer timesteps, in random order."""
    return st.lists(
        st.integers(min_value=0, max_value=max_value), min_size=k, max_size=k, unique=True
    )


def timestep_tuples(k: int, max_value: int = MAX_TIMESTEP) -> st.SearchStrategy[list[int]]:
    """k non-negative integer timesteps, repeats allowed (like starts l_k)."""
    return st.lists(st.integers(min_value=0, max_value=max_value), min_size=k, max_size=k)


@st.composite
def equidistant_triplets(draw: st.DrawFn, max_value: int = MAX_TIMESTEP // 2) -> list[int]:
    """Distinct timesteps [lo, mid, hi] (shuffled) with mid - lo == hi - mid."""
    lo = draw(st.integers(min_value=0, max_value=max_value))
    gap = draw(st.integers(min_value=1, max_value=max_value))
    values = [lo, lo + gap, lo + 2 * gap]
    return draw(st.permutations(values))


@st.composite
def tuple_provenance(
    draw: st.DrawFn,
    k: int,
    n_checkpoints: int = 6,
    spacing: int = 5000,
    max_start: int = 949,
) -> tuple[list[int], list[int]]:
    """(total timesteps, starts) of a tuple with distinct totals, checkpoints ``spacing`` apart."""
    checkpoints = draw(st.lists(st.integers(0, n_checkpoints - 1), min_size=k, max_size=k))
    starts = draw(st.lists(st.integers(0, max_start), min_size=k, max_size=k))
    totals = [spacing * c + s for c, s in zip(checkpoints, starts, strict=True)]
    assume(len(set(totals)) == k)
    return totals, starts


def finite_floats(min_value: float = -1e3, max_value: float = 1e3) -> st.SearchStrategy[float]:
    """Finite floats in a range."""
    return st.floats(
        min_value=min_value, max_value=max_value, allow_nan=False, allow_infinity=False
    )


@st.composite
def scores_and_relevance(
    draw: st.DrawFn, min_size: int = 1, max_size: int = 60
) -> tuple[np.ndarray, np.ndarray]:
    """Score vector and a non-negative relevance vector (not all zero) of equal length."""
    n = draw(st.integers(min_value=min_size, max_value=max_size))
    scores = draw(hnp.arrays(np.float64, n, elements=finite_floats(-100.0, 100.0)))
    relevance = draw(hnp.arrays(np.float64, n, elements=st.integers(0, 20).map(float)))
    if not relevance.any():
        relevance[draw(st.integers(0, n - 1))] = 1.0
    return scores, relevance


@st.composite
def g_hat_and_labels(
    draw: st.DrawFn, k: int, bound: float = 10.0, hard: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Predicted returns (B, k) and labels (B, k) of valid tuples.

    Labels come from distinct timesteps labelled by eq. 4.1a (k = 2) or 4.2a (k = 3);
    with ``hard`` the triplet tie (label 0.5) is excluded.
    """
    from snake_trex.preference.labels import label_pair, label_triplet

    b = draw(st.integers(min_value=1, max_value=6))
    rows = []
    for _ in range(b):
        ts = draw(distinct_timesteps(k, 1000))
        labels = label_pair(ts) if k == 2 else label_triplet(ts)
        if hard:
            assume(bool(np.all((labels == 0) | (labels == 1))))
        rows.append(labels)
    g_hat = draw(hnp.arrays(np.float64, (b, k), elements=finite_floats(-bound, bound)))
    return g_hat, np.stack(rows).astype(np.float64)


@st.composite
def trajectories(
    draw: st.DrawFn,
    min_length: int = 2,
    max_length: int = 20,
    timestep: int | None = None,
    action_dim: int | None = None,
) -> Trajectory:
    """A small random :class:`Trajectory` with finite values; with ``action_dim``, with
    its steps too: actions, terminations and resets (each terminated step is followed by
    an episode start, and other steps may begin one: a time limit) and start states."""
    length = draw(st.integers(min_value=min_length, max_value=max_length))
    values = st.floats(-10, 10, width=32)
    states = draw(hnp.arrays(np.float32, (length, OBS_DIM), elements=values))
    per_step = hnp.arrays(np.float64, length, elements=finite_floats(-10.0, 10.0))
    fields = {
        "states": states,
        "distance": draw(per_step),
        "reward": draw(per_step),
        "power_reward": draw(per_step),
        "timestep": draw(st.integers(0, 10**7)) if timestep is None else timestep,
    }
    if action_dim is None:
        return Trajectory(**fields)
    terminated = draw(hnp.arrays(np.bool_, length))
    episode_start = draw(hnp.arrays(np.bool_, length))
    episode_start[0] = True
    episode_start[1:] |= terminated[:-1]
    n_starts = int(episode_start.sum())
    return Trajectory(
        **fields,
        terminated=terminated,
        actions=draw(hnp.arrays(np.float32, (length, action_dim), elements=values)),
        episode_start=episode_start,
        start_states=draw(hnp.arrays(np.float32, (n_starts, OBS_DIM), elements=values)),
    )


@st.composite
def trajectory_sets(
    draw: st.DrawFn,
    min_size: int = 1,
    max_size: int = 5,
    max_length: int = 12,
    action_dim: int | None = None,
) -> list[Trajectory]:
    """Trajectories of one common length with distinct timesteps (one file's content);
    with their steps when ``action_dim`` is given."""
    n = draw(st.integers(min_value=min_size, max_value=max_size))
    length = draw(st.integers(min_value=2, max_value=max_length))
    steps = draw(st.lists(st.integers(0, 10**7), min_size=n, max_size=n, unique=True))
    return [draw(trajectories(length, length, timestep=t, action_dim=action_dim)) for t in steps]
