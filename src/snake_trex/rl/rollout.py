"""Demonstrations: each checkpoint acts for one episode of Λ steps (section 4.1, steps 2-4).

Per step the roll-out stores the observation *reached* by the step (the state the
step's reward belongs to; the learned-reward wrapper scores the same state), the
distance d, the total reward r (eq. 2.30a) and the power reward r^p (eq. 2.29a; the
snake only), and the step itself: the action the environment received and whether the
step began an episode, with the observations the episodes began from (format 4 of
:mod:`snake_trex.preference.trajectories`; what reward nets reading actions or
transitions need, ``reward_net.inputs``). Recording them draws nothing: the states and
rewards are the same bytes as before they were recorded.

In an environment with the time feature (``env.time_feature``,
:mod:`snake_trex.envs.tasks`) the actor acts on the observation with the feature, as it
was trained, and the trajectory records the task's own observation without it, the
states the reward nets are trained on and score.

Whether the checkpoints act deterministically (the Gaussian's mean) or sample, and the
target velocity of the roll-outs (the snake's; None for a standard task), are
parameters (docs/rl.md, "Demonstrations").

An episode that ends before Λ steps (a Hopper that falls: ``terminated``, or a task's
own time limit shorter than Λ) is followed by a reset, and the roll-out goes on until
it has Λ steps, as T-REX's MuJoCo roll-outs went on to a minimum length; the step that
terminated is marked in the trajectory's ``terminated``, and the reached state stored
for it is the terminal one.

The checkpoints are independent (each is rolled out from a reset with its own seed), so
``workers`` processes may share them out; the trajectories are the same bytes for any
number of workers (tested). The ``rollout`` stage runs alone on the pipeline's critical
path, so ``rollout.workers: 2`` keeps both cores busy there.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Protocol, TypeVar

import gymnasium as gym
import numpy as np

from snake_trex.envs.snake import EPISODE_LENGTH
from snake_trex.envs.tasks import has_time_feature, make_task_env, task_observation
from snake_trex.preference.trajectories import Trajectory
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.checkpoints import Checkpoint, load_checkpoint

log = logging.getLogger(__name__)

Job = TypeVar("Job")
Result = TypeVar("Result")


class Actor(Protocol):
    """What a roll-out needs of a policy: :class:`NumpyGaussianActor`, or one wrapping it
    (D-REX's ε-greedy noise, :class:`snake_trex.rl.noise_rollout.EpsilonGreedyActor`)."""

    def act(self, observation: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
        """The step's action: the mean if ``rng`` is None, else sampled from ``rng``."""
        ...


@dataclass(frozen=True)
class RolloutSettings:
    """How a policy is rolled out: Λ steps (at a fixed target velocity for the snake; None
    for a task without one), sampled or not."""

    steps: int = EPISODE_LENGTH
    target_velocity: float | None = 0.1
    deterministic: bool = False
    seed: int = 0

    def __post_init__(self) -> None:
        if self.steps <= 0:
            raise ValueError(f"steps: must be positive, got {self.steps}")
        if self.target_velocity is not None and not self.target_velocity >= 0:
            raise ValueError(f"target_velocity: must be >= 0, got {self.target_velocity}")


def rollout(
    actor: Actor,
    env: gym.Env,
    settings: RolloutSettings,
    timestep: int,
    seed: int,
) -> Trajectory:
    """Λ steps of ``actor`` in ``env`` from a reset seeded with ``seed`` (which also seeds
    the sampling); an episode that ends early is followed by a reset (module docstring).

    For the snake (an env with ``episode_length``) the episode is made Λ steps long.
    """
    rng = None if settings.deterministic else np.random.default_rng(seed)
    if hasattr(env, "episode_length"):
        env.episode_length = settings.steps
    options = None
    if settings.target_velocity is not None:
        options = {"target_velocity": settings.target_velocity}
    obs, _ = env.reset(seed=seed, options=options)
    timed = has_time_feature(env)  # the actor sees the time feature, the record does not
    n = settings.steps
    states = np.empty((n, task_observation(obs, timed).shape[0]), dtype=np.float32)
    actions = np.empty((n, *env.action_space.shape), dtype=np.float32)
    distance = np.empty(n)
    reward = np.empty(n)
    power: np.ndarray | None = np.empty(n)
    terminated = np.zeros(n, dtype=bool)
    episode_start = np.zeros(n, dtype=bool)
    episode_start[0] = True
    start_states = [np.asarray(task_observation(obs, timed), dtype=np.float32)]
    for k in range(n):
        action = actor.act(obs.astype(np.float64), rng)
        actions[k] = action
        obs, r, ended, truncated, info = env.step(action)
        states[k] = task_observation(obs, timed)
        distance[k] = info["distance"]
        reward[k] = r
        if power is not None:
            if "reward_power" in info:
                power[k] = info["reward_power"]
            else:
                power = None  # a task without a power reward
        terminated[k] = ended
        if (ended or truncated) and k < n - 1:
            obs, _ = env.reset(options=options)
            episode_start[k + 1] = True
            start_states.append(np.asarray(task_observation(obs, timed), dtype=np.float32))
    return Trajectory(
        states,
        distance,
        reward,
        power,
        timestep,
        terminated,
        actions=actions,
        episode_start=episode_start,
        start_states=np.stack(start_states),
    )


def rollout_checkpoints(
    checkpoints: Sequence[Checkpoint],
    settings: RolloutSettings,
    env_kwargs: dict | None = None,
    progress: bool = False,
    workers: int = 1,
) -> list[Trajectory]:
    """One trajectory per checkpoint; checkpoint i is rolled out with seed ``seed + i``.

    ``workers`` > 1 shares the checkpoints out to that many processes (same results).
    """
    jobs = [(i, ckpt, settings, dict(env_kwargs or {})) for i, ckpt in enumerate(checkpoints)]
    return map_jobs(_rollout_job, jobs, workers, progress)


def map_jobs(
    function: Callable[[Job], Result],
    jobs: Sequence[Job],
    workers: int,
    progress: bool = False,
    description: str = "roll-outs",
) -> list[Result]:
    """``function`` of every job, in the jobs' order, in this process (``workers`` 1) or
    shared out to ``workers`` processes (forkserver); the jobs must be independent."""
    if workers < 1:
        raise ValueError(f"workers: must be >= 1, got {workers}")
    if workers == 1 or len(jobs) < 2:
        return list(_progress(map(function, jobs), len(jobs), progress, description))
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    context = multiprocessing.get_context("forkserver")
    with ProcessPoolExecutor(min(workers, len(jobs)), mp_context=context) as pool:
        return list(_progress(pool.map(function, jobs), len(jobs), progress, description))


_ENV: dict[str, gym.Env] = {}  # one environment per process, reused (reset per roll-out)


def process_env(env_kwargs: dict) -> gym.Env:
    """This process's environment of ``env_kwargs``, made once and reused (every roll-out
    resets it with its own seed); torch is kept to one thread in the process."""
    key = repr(sorted(env_kwargs.items()))
    if key not in _ENV:
        import torch

        torch.set_num_threads(1)
        _ENV.clear()
        _ENV[key] = make_task_env(**env_kwargs)
    return _ENV[key]


def _rollout_job(job: tuple[int, Checkpoint, RolloutSettings, dict]) -> Trajectory:
    """Roll checkpoint ``i`` out with seed ``settings.seed + i`` (in any process)."""
    i, ckpt, settings, env_kwargs = job
    env = process_env(env_kwargs)
    model, vec_normalize = load_checkpoint(ckpt, env_kwargs=env_kwargs)
    actor = NumpyGaussianActor.from_sb3(model, vec_normalize)
    traj = rollout(actor, env, settings, ckpt.timestep, settings.seed + i)
    log.debug(
        "checkpoint %d: distance %.2f m, return %.1f",
        ckpt.timestep,
        traj.cumulative_distance,
        traj.cumulative_reward,
    )
    return traj


def _progress(items: Iterable, total: int, enabled: bool, description: str):  # type: ignore[no-untyped-def]
    """``items`` with a progress bar that appears with the first result: a job that fails at
    once (an environment that cannot be made) leaves only its error on the terminal."""
    if not enabled:
        yield from items
        return
    from rich.progress import track

    items = iter(items)
    first = next(items, _NOTHING)
    if first is _NOTHING:
        return
    yield from track(itertools.chain([first], items), total=total, description=description)


_NOTHING = object()
