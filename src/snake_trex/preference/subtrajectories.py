"""Sub-trajectory sampling of section 4.1 (table 4.2).

From each training trajectory ``τ_{t_i}`` (Λ steps), ``n = 100`` sub-trajectories
``τ_{t_i, l_k}`` of length ``λ = 50`` are cut.  The start ``l_k`` is drawn from the
discrete uniform distribution ``U[a, b]`` with ``a = 0`` and ``b = Λ - λ - 1``
*inclusive* (the thesis' b is "the latest point of time a subtrajectory can start"),
so the last state of a trajectory is never part of a sub-trajectory.  Only the states
are kept; ``t_i`` and ``l_k`` are kept alongside for labelling (section 4.2).

The total timestep of a sub-trajectory is ``t_i + l_k``.  A trajectory of a task whose
episodes can end early (Hopper) holds Λ steps over several episodes (the roll-out resets
and goes on, :mod:`snake_trex.rl.rollout`); its sub-trajectories are cut the same way, so
some span a reset, as T-REX's snippets of concatenated roll-outs did.  The ground-truth
return of each sub-trajectory's source trajectory is kept too, for approaches that rank
by return (T-REX's labels) instead of by timestep, and so is its noise level ε when the
trajectories are D-REX's noise roll-outs (:mod:`snake_trex.preference.noise_ranking`).

What a sub-trajectory holds per step is the reward net's input (``reward_net.inputs``,
:mod:`snake_trex.preference.reward_inputs`): the thesis' reached observation s', or s'
with the step's action, or the transition (s, s'). The starts are drawn the same way
for every kind, so the same generator cuts the same steps whatever the net reads.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from snake_trex.preference.reward_inputs import InputLayout, layout_of, trajectory_inputs
from snake_trex.preference.trajectories import Trajectory

N_SUB = 100
"""Sub-trajectories per training trajectory, n (section 4.1)."""
SUB_LEN = 50
"""Sub-trajectory length λ (section 4.1)."""


@dataclass(frozen=True)
class SubTrajectories:
    """A pool of sub-trajectories (table 4.2) with their provenance.

    Attributes:
        states: (S, λ, F) float32, the reward net's inputs per step (F = ``layout.size``;
            the observations, D values, for the thesis' ``observation``).
        trajectory_index: (S,) int64 index of the source trajectory in the input list.
        checkpoint_timestep: (S,) int64 ``t_i`` of the source trajectory.
        start: (S,) int64 start ``l_k`` inside the source trajectory.
        trajectory_return: (S,) float64 ground-truth return ``Σ r`` of the source
            trajectory (None for a pool built without it).
        noise: (S,) float64 noise level ε of the source trajectory (D-REX), or None
            when the trajectories have none (the checkpoints' demonstrations).
        layout: what ``states`` holds per step; None for the observations alone.
    """

    states: np.ndarray
    trajectory_index: np.ndarray
    checkpoint_timestep: np.ndarray
    start: np.ndarray
    trajectory_return: np.ndarray | None = None
    noise: np.ndarray | None = None
    layout: InputLayout | None = None

    @property
    def total_timestep(self) -> np.ndarray:
        """``t_i + l_k`` per sub-trajectory (section 4.2), (S,) int64."""
        return self.checkpoint_timestep + self.start

    def __len__(self) -> int:
        return int(self.states.shape[0])


def sample_starts(length: int, n_sub: int, sub_len: int, rng: np.random.Generator) -> np.ndarray:
    """Draw ``n_sub`` starts ``l_k ~ U[0, Λ - λ - 1]`` (inclusive), section 4.1."""
    if sub_len < 1:
        raise ValueError(f"sub-trajectory length must be >= 1, got {sub_len}")
    if length < sub_len + 1:
        raise ValueError(
            f"a trajectory of {length} steps is too short for sub-trajectories of {sub_len} "
            f"steps: need Λ >= λ + 1 so that b = Λ - λ - 1 >= 0"
        )
    if n_sub < 0:
        raise ValueError(f"n_sub must be >= 0, got {n_sub}")
    # integers(low, high) excludes high, so the last start is Λ - λ - 1 = b.
    return rng.integers(0, length - sub_len, size=n_sub, dtype=np.int64)


def sample_subtrajectories(
    trajectories: Sequence[Trajectory],
    n_sub: int = N_SUB,
    sub_len: int = SUB_LEN,
    rng: np.random.Generator | None = None,
    inputs: str = "observation",
) -> SubTrajectories:
    """Cut ``n_sub`` random sub-trajectories of ``sub_len`` steps from every trajectory.

    Section 4.1, step (5).  The result is ordered trajectory by trajectory (in the input
    order), ``n_sub`` per trajectory, and is a pure function of the inputs and ``rng``
    (starts are drawn one trajectory at a time, in input order). The pool has noise
    levels when every trajectory has one (ValueError when only some have). Each step
    holds the net's ``inputs`` (module docstring; ValueError when a trajectory lacks
    the steps' actions or start states those need).
    """
    if rng is None:
        raise ValueError("pass an explicit numpy.random.Generator for reproducibility")
    if len(trajectories) == 0:
        raise ValueError("need at least one trajectory")
    dims = {t.obs_dim for t in trajectories}
    if len(dims) != 1:
        raise ValueError(f"trajectories of different observation sizes {sorted(dims)}")
    layout = layout_of(trajectories, inputs)
    noisy = {t.noise is not None for t in trajectories}
    if len(noisy) != 1:
        raise ValueError("either every trajectory has a noise level or none has")
    offsets = np.arange(sub_len, dtype=np.int64)
    states = np.empty((len(trajectories) * n_sub, sub_len, layout.size), dtype=np.float32)
    starts = np.empty(len(trajectories) * n_sub, dtype=np.int64)
    for i, trajectory in enumerate(trajectories):
        block = slice(i * n_sub, (i + 1) * n_sub)
        starts[block] = sample_starts(trajectory.length, n_sub, sub_len, rng)
        steps = trajectory_inputs(trajectory, layout)  # the states alone for "observation"
        states[block] = steps[starts[block, None] + offsets]
    index = np.repeat(np.arange(len(trajectories), dtype=np.int64), n_sub)
    checkpoint = np.array([t.timestep for t in trajectories], dtype=np.int64)[index]
    returns = np.array([t.cumulative_reward for t in trajectories], dtype=np.float64)[index]
    noise = None
    if noisy == {True}:
        noise = np.array([t.noise for t in trajectories], dtype=np.float64)[index]
    return SubTrajectories(
        states=states,
        trajectory_index=index,
        checkpoint_timestep=checkpoint,
        start=starts,
        trajectory_return=returns,
        noise=noise,
        layout=layout,
    )
