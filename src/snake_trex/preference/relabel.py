"""Iterative relabelling by a scripted teacher (issue 20 (h); beyond the thesis' offline setting).

The thesis learns R̂ once, offline, from the demonstrations' timesteps. Online
preference learning (Christiano et al. 2017; imitation's ``PreferenceComparisons`` with
its synthetic gatherer) instead keeps asking a teacher about the agent's own behaviour.
Here the teacher is scripted: it prefers the snippet with the higher ground-truth return
``Σ r`` (eq. 2.30a) over its λ steps.

One round's queries (:func:`teacher_pairs`): ``n_pairs`` pairs, each of one snippet of
the agent's own roll-outs and one snippet of a training demonstration (so the labels tell
R̂ where the agent's behaviour stands against what was demonstrated), both λ steps at
starts ``l ~ U[0, Λ - λ - 1]`` as in section 4.1, the two members in random order. Pairs
whose snippets have equal returns are redrawn. The labels are one-hot on the preferred
member, as eq. 4.1a's pair labels, so the thesis' losses train on them unchanged. Each
snippet's steps hold the reward net's inputs (``reward_net.inputs``,
:mod:`snake_trex.preference.reward_inputs`), as the net's offline tuples do.

Everything here is a pure function of its inputs and the ``numpy.random.Generator``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from snake_trex.preference.approaches import PreferenceDataset
from snake_trex.preference.reward_inputs import InputLayout, layout_of, trajectory_inputs
from snake_trex.preference.subtrajectories import sample_starts
from snake_trex.preference.trajectories import Trajectory

RELABEL_APPROACH = "teacher_pair"
"""``PreferenceDataset.approach`` of the teacher's pairs."""


def _snippets(
    trajectories: Sequence[Trajectory],
    n: int,
    sub_len: int,
    rng: np.random.Generator,
    layout: InputLayout,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``n`` random snippets: (n, λ, F) inputs, (n,) true returns, starts, timesteps."""
    length = trajectories[0].length
    if any(t.length != length for t in trajectories):
        raise ValueError("trajectories of different lengths")
    which = rng.integers(0, len(trajectories), size=n)
    starts = sample_starts(length, n, sub_len, rng)  # section 4.1's l ~ U[0, Λ - λ - 1]
    offsets = np.arange(sub_len)
    steps = {int(w): trajectory_inputs(trajectories[w], layout) for w in np.unique(which)}
    states = np.stack([steps[int(w)][s + offsets] for w, s in zip(which, starts, strict=True)])
    returns = np.array(
        [trajectories[w].reward[s : s + sub_len].sum() for w, s in zip(which, starts, strict=True)]
    )
    stamps = np.array([trajectories[w].timestep for w in which], dtype=np.int64) + starts
    return states.astype(np.float32), returns, starts, stamps


def teacher_labels(returns: np.ndarray) -> np.ndarray:
    """(M, 2) true snippet returns -> (M, 2) float32 one-hot labels on the higher return.

    ValueError on a tie (the teacher has no preference; :func:`teacher_pairs` redraws).
    """
    returns = np.asarray(returns, dtype=np.float64)
    if returns.ndim != 2 or returns.shape[1] != 2:
        raise ValueError(f"returns: expected shape (M, 2), got {returns.shape}")
    if np.any(returns[:, 0] == returns[:, 1]):
        raise ValueError("returns: a pair of equal returns has no preferred member")
    return (returns == returns.max(axis=1, keepdims=True)).astype(np.float32)


def teacher_pairs(
    agent: Sequence[Trajectory],
    demonstrations: Sequence[Trajectory],
    n_pairs: int,
    sub_len: int,
    rng: np.random.Generator,
    max_rounds: int = 100,
    inputs: str = "observation",
) -> tuple[PreferenceDataset, np.ndarray]:
    """One round's labelled pairs (module docstring) and their (M, 2) true snippet returns.

    Each step holds the net's ``inputs`` (``reward_net.inputs``).

    The round's pool of snippets is the M agent snippets followed by the M demonstration
    snippets, so a member index (``members``) below M is the agent's (:func:`is_agent`).
    ``total_timesteps`` holds the source's timestep plus the start (the agent's timestep
    is its training timestep when it was rolled out).
    """
    if n_pairs < 1:
        raise ValueError(f"n_pairs must be >= 1, got {n_pairs}")
    if not agent or not demonstrations:
        raise ValueError("teacher_pairs needs agent roll-outs and demonstrations")
    layout = layout_of(demonstrations, inputs)
    a_states, a_ret, a_start, a_stamp = _snippets(agent, n_pairs, sub_len, rng, layout)
    d_states, d_ret, d_start, d_stamp = _snippets(demonstrations, n_pairs, sub_len, rng, layout)
    for _ in range(max_rounds):
        tied = np.flatnonzero(a_ret == d_ret)
        if tied.size == 0:
            break
        d_states[tied], d_ret[tied], d_start[tied], d_stamp[tied] = _snippets(
            demonstrations, tied.size, sub_len, rng, layout
        )
    else:
        raise RuntimeError(f"{tied.size} teacher pairs still tied after {max_rounds} redraws")
    agent_first = rng.random(n_pairs) < 0.5

    def arrange(agent_part: np.ndarray, demo_part: np.ndarray) -> np.ndarray:
        """(M, 2, ...) with the agent's member first where ``agent_first``, else second."""
        first = agent_first.reshape(-1, *[1] * (agent_part.ndim - 1))
        return np.stack(
            [np.where(first, agent_part, demo_part), np.where(first, demo_part, agent_part)], 1
        )

    returns = arrange(a_ret, d_ret)
    dataset = PreferenceDataset(
        states=np.ascontiguousarray(arrange(a_states, d_states), dtype=np.float32),
        labels=teacher_labels(returns),
        total_timesteps=arrange(a_stamp, d_stamp),
        starts=arrange(a_start, d_start),
        members=arrange(np.arange(n_pairs), np.arange(n_pairs, 2 * n_pairs)),
        approach=RELABEL_APPROACH,
        layout=layout,
    )
    return dataset, returns


def is_agent(dataset: PreferenceDataset) -> np.ndarray:
    """(M, 2) bool: which members of :func:`teacher_pairs`' tuples are the agent's snippets."""
    return dataset.members < len(dataset)


def agent_preferred_share(dataset: PreferenceDataset) -> float:
    """Share of the teacher's pairs in which the agent's snippet is the preferred one."""
    return float(dataset.labels[is_agent(dataset)].mean())
