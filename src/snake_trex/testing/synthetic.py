"""Synthetic trajectories with a known per-state reward, for simulator-free tests.

They mimic the structure the thesis relies on (sections 4.1-4.2) without MuJoCo:

* trajectory i comes from "checkpoint" ``t_i = timestep_spacing * i`` and has a
  quality ``q_i = quality_max * i / (N - 1)`` that rises with ``t_i``;
* within an episode the agent warms up: the quality-dependent part of the state ramps
  from 0 to full over the first ``warmup`` steps, so the start of a good trajectory
  can be worse than the end of a poorer one (what the monotonicity check guards
  against);
* the true per-state reward is a fixed, known function of the state
  (:func:`true_reward`): ``r(s) = s_0 + 0.5 s_1 - 0.5 s_2^2``.

States (27 values, float32): ``s_0, s_1`` have mean ``drift * q_i * ramp(t)``;
``s_2`` has standard deviation ``exp(-q_i)`` (better policies waste less power);
dims 3..25 are nuisance noise; ``s_26`` is a constant target velocity of 0.1 m/s.
Per-step ``reward`` is :func:`true_reward`, ``distance`` is ``0.01 * max(s_0, 0)``
and ``power_reward`` is ``exp(-s_2^2)``. With ``action_dim`` > 0 a trajectory also has
its steps (``reward_net.inputs`` beyond the observation): standard-normal actions
clipped to [-1, 1], drawn after the states, and one episode from a start state of noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from snake_trex.preference.trajectories import OBS_DIM, Trajectory

TARGET_VELOCITY = 0.1


def true_reward(states: np.ndarray) -> np.ndarray:
    """The known per-state reward ``r(s) = s_0 + 0.5 s_1 - 0.5 s_2^2``: (..., 27) -> (...)."""
    s = np.asarray(states, dtype=np.float64)
    return s[..., 0] + 0.5 * s[..., 1] - 0.5 * s[..., 2] ** 2


@dataclass(frozen=True)
class SyntheticConfig:
    """Parameters of :func:`make_trajectories` (see the module docstring)."""

    n_trajectories: int = 300
    length: int = 1000
    timestep_spacing: int = 5000
    quality_max: float = 1.5
    drift: float = 1.0
    noise: float = 0.5
    warmup: int = 100
    action_dim: int = 0
    """Actions per step; 0: the trajectories are recorded without their steps."""


def make_trajectory(
    quality: float, timestep: int, config: SyntheticConfig, rng: np.random.Generator
) -> Trajectory:
    """One synthetic trajectory of ``config.length`` steps at the given quality."""
    length = config.length
    ramp = np.minimum(1.0, (np.arange(length) + 1.0) / max(config.warmup, 1))
    states = config.noise * rng.standard_normal((length, OBS_DIM))
    states[:, 0] += config.drift * quality * ramp
    states[:, 1] += config.drift * quality * ramp
    states[:, 2] = np.exp(-quality) * rng.standard_normal(length)
    states[:, OBS_DIM - 1] = TARGET_VELOCITY
    states = states.astype(np.float32)
    steps = {}
    if config.action_dim:
        actions = np.clip(rng.standard_normal((length, config.action_dim)), -1.0, 1.0)
        start = config.noise * rng.standard_normal((1, OBS_DIM))
        start[:, OBS_DIM - 1] = TARGET_VELOCITY
        steps = {
            "actions": actions.astype(np.float32),
            "episode_start": np.arange(length) == 0,
            "start_states": start.astype(np.float32),
        }
    return Trajectory(
        states=states,
        distance=0.01 * np.maximum(states[:, 0].astype(np.float64), 0.0),
        reward=true_reward(states),
        power_reward=np.exp(-(states[:, 2].astype(np.float64) ** 2)),
        timestep=int(timestep),
        **steps,
    )


def make_trajectories(
    config: SyntheticConfig | None = None, rng: np.random.Generator | None = None
) -> list[Trajectory]:
    """``config.n_trajectories`` trajectories in checkpoint order, quality rising with t_i."""
    config = config or SyntheticConfig()
    if rng is None:
        raise ValueError("pass an explicit numpy.random.Generator for reproducibility")
    n = config.n_trajectories
    qualities = config.quality_max * np.arange(n) / max(n - 1, 1)
    return [
        make_trajectory(float(q), config.timestep_spacing * i, config, rng)
        for i, q in enumerate(qualities)
    ]


def make_preference_states(
    n_tuples: int, tuple_size: int, sub_len: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Random (M, k, λ, 27) float32 states and one-hot-on-last (M, k) labels.

    For speed benchmarks, where only the shapes matter.
    """
    states = rng.standard_normal((n_tuples, tuple_size, sub_len, OBS_DIM), dtype=np.float32)
    labels = np.zeros((n_tuples, tuple_size), dtype=np.float32)
    labels[:, -1] = 1.0
    return states, labels
