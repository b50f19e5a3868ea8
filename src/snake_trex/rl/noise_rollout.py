"""D-REX's noise roll-outs: one checkpoint rolled out with ε-greedy action noise.

Beyond the thesis (issue 20). D-REX (Brown, Goo and Niekum, CoRL 2019, "Better-than-
Demonstrator Imitation Learning via Automatically-Ranked Demonstrations") ranks
demonstrations without a human: one good policy is rolled out with action noise at
graded levels, and a roll-out with less noise is taken to be better than one with more
(:mod:`snake_trex.preference.noise_ranking` makes the labels). Its noise is ε-greedy
(its MuJoCo code's ``NoiseInjectedPolicy`` with ``'epsilon'``): at every step, with
probability ε, a uniformly random action of the action space replaces the policy's.
Its MuJoCo experiments rolled out 5 episodes at each of 20 levels ε = 0, 0.05, ..., 0.95
(``np.arange(0., 1.0, 0.05)``); here the levels and the episodes per level are
``noise_rollout.levels`` and ``noise_rollout.episodes_per_level``.

The good policy is the demonstrator's *last* checkpoint: the thesis ranks later
checkpoints as better (section 4.1), so the last is the best by its own assumption
(never one chosen by its ground-truth return, which would leak the true reward into
the labels). D-REX's own policy was behavioural cloning of the demonstrations. With
``--last-training`` (study 4) it is the last *training* checkpoint instead
(:func:`last_training_checkpoint`), so that no extrapolation checkpoint acts.

A noise roll-out is a :func:`snake_trex.rl.rollout.rollout` of Λ steps at the target
velocity of ``rollout``, with the policy's mean action or a Gaussian sample for the
steps the noise leaves to the policy (``rollout.deterministic``). Roll-out ``j`` (level
``l``, episode ``e``: ``j = l * K + e`` for K episodes per level) has seed ``seed + j``
as the checkpoints' roll-outs have ``seed + i``: it seeds the environment's reset and
the policy's sampling exactly as there, and a generator of its own,
``default_rng([seed + j, 1])``, draws the noise (per step one uniform number against ε,
and the uniform action when it is below). So ε = 0 is the plain roll-out of the same
seed (tested), and the trajectories are the same bytes for any number of workers. A
trajectory's ``timestep`` is ``j``, unique in its file, and its ``noise`` is ε.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, replace

import gymnasium as gym
import numpy as np

from snake_trex.preference.trajectories import Trajectory, check_noise_level
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.checkpoints import Checkpoint, load_checkpoint
from snake_trex.rl.rollout import RolloutSettings, map_jobs, process_env, rollout

log = logging.getLogger(__name__)

NOISE_STREAM = 1
"""Second entropy word of the noise generator: ``default_rng([seed + j, NOISE_STREAM])``."""


@dataclass(frozen=True)
class NoiseSchedule:
    """D-REX's noise levels ε (distinct, each in [0, 1]) and roll-outs per level K."""

    levels: tuple[float, ...]
    episodes_per_level: int

    def __post_init__(self) -> None:
        levels = tuple(check_noise_level(v) for v in self.levels)
        if not levels:
            raise ValueError("levels: needs at least one noise level")
        if len(set(levels)) != len(levels):
            raise ValueError(f"levels: must be distinct, got {list(levels)}")
        if self.episodes_per_level < 1:
            raise ValueError(f"episodes_per_level: must be >= 1, got {self.episodes_per_level}")
        object.__setattr__(self, "levels", levels)

    def runs(self) -> list[tuple[int, float]]:
        """``(j, ε)`` of every roll-out, level by level in the given order, K per level."""
        k = self.episodes_per_level
        return [(li * k + e, eps) for li, eps in enumerate(self.levels) for e in range(k)]


@dataclass(frozen=True)
class EpsilonGreedyActor:
    """D-REX's ε-greedy noise around a policy: with probability ``epsilon`` a step's
    action is uniform over [low, high] (the action space), else the policy's.

    ``rng`` is the noise's own generator (advanced by every :meth:`act`); the policy's
    sampling keeps the generator the roll-out passes.
    """

    actor: NumpyGaussianActor
    epsilon: float
    low: np.ndarray
    high: np.ndarray
    rng: np.random.Generator

    def __post_init__(self) -> None:
        object.__setattr__(self, "epsilon", check_noise_level(self.epsilon))
        if not (np.all(np.isfinite(self.low)) and np.all(np.isfinite(self.high))):
            raise ValueError("ε-greedy noise needs a bounded action space")

    def act(self, observation: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
        """A random action with probability ε, else ``actor.act(observation, rng)``."""
        if self.rng.random() < self.epsilon:
            return self.rng.uniform(self.low, self.high)
        return self.actor.act(observation, rng)


def noise_rollout(
    actor: NumpyGaussianActor,
    env: gym.Env,
    settings: RolloutSettings,
    epsilon: float,
    index: int,
) -> Trajectory:
    """Roll-out ``index`` (seed ``settings.seed + index``) of ``actor`` with ε-greedy
    noise ``epsilon`` (module docstring); its ``timestep`` is ``index``."""
    seed = settings.seed + index
    space = env.action_space
    noisy = EpsilonGreedyActor(
        actor,
        epsilon,
        np.asarray(space.low, dtype=np.float64),
        np.asarray(space.high, dtype=np.float64),
        np.random.default_rng([seed, NOISE_STREAM]),
    )
    return replace(rollout(noisy, env, settings, index, seed), noise=epsilon)


def rollout_noise(
    checkpoint: Checkpoint,
    schedule: NoiseSchedule,
    settings: RolloutSettings,
    env_kwargs: dict | None = None,
    progress: bool = False,
    workers: int = 1,
) -> list[Trajectory]:
    """Every roll-out of ``schedule`` of ``checkpoint``, in the order of
    :meth:`NoiseSchedule.runs`; ``workers`` > 1 shares them out (same results)."""
    env_kwargs = dict(env_kwargs or {})
    model, vec_normalize = load_checkpoint(checkpoint, env_kwargs=env_kwargs)
    actor = NumpyGaussianActor.from_sb3(model, vec_normalize)
    jobs = [(j, eps, actor, settings, env_kwargs) for j, eps in schedule.runs()]
    return map_jobs(_noise_job, jobs, workers, progress, "noise roll-outs")


def _noise_job(job: tuple[int, float, NumpyGaussianActor, RolloutSettings, dict]) -> Trajectory:
    """Roll-out ``j`` at noise ``ε`` (in any process)."""
    j, epsilon, actor, settings, env_kwargs = job
    traj = noise_rollout(actor, process_env(env_kwargs), settings, epsilon, j)
    log.debug(
        "noise %.2f, roll-out %d: distance %.2f m, return %.1f",
        epsilon,
        j,
        traj.cumulative_distance,
        traj.cumulative_reward,
    )
    return traj


def last_checkpoint(checkpoints: Sequence[Checkpoint]) -> Checkpoint:
    """The demonstrator's last checkpoint (the latest timestep): the best policy by the
    thesis' own ranking of checkpoints (section 4.1), never chosen by its return."""
    if not checkpoints:
        raise ValueError("no checkpoints")
    return max(checkpoints, key=lambda c: c.timestep)


def last_training_checkpoint(checkpoints: Sequence[Checkpoint], n_train: int) -> Checkpoint:
    """The last of the first ``n_train`` checkpoints by timestep: the latest policy whose
    roll-out is a training demonstration (``data.n_train``), so that D-REX's roll-outs
    never start from an extrapolation (test) checkpoint (study 4, docs/calibration.md)."""
    if n_train < 1 or n_train > len(checkpoints):
        raise ValueError(f"data.n_train = {n_train}, but there are {len(checkpoints)} checkpoints")
    return sorted(checkpoints, key=lambda c: c.timestep)[n_train - 1]


__all__ = [
    "EpsilonGreedyActor",
    "NoiseSchedule",
    "last_checkpoint",
    "last_training_checkpoint",
    "noise_rollout",
    "rollout_noise",
]
