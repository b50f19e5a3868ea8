"""The task an environment stage runs on: the snake, or a Gymnasium MuJoCo locomotion task.

``env.task`` in a params file selects it. ``snake`` is the thesis' robot
(:class:`~snake_trex.envs.snake.PlanarSnakeEnv`, section 2.4); any other value is a
registered Gymnasium id such as ``HalfCheetah-v5`` or ``Hopper-v5`` (the calibration
pipeline, docs/calibration.md), made with ``gymnasium.make`` and its own time limit.

Every task's ``step`` reports what the pipeline measures in ``info``: ``distance``, the
step's displacement along x (for a standard task: the torso's ``qpos[0]``, the x
position the task itself reports), and at an episode's last step ``episode_distance``.
The ground-truth reward is the task's own. Only the snake has a power reward
(``reward_power``, eq. 2.29a) and a target velocity; for standard tasks they are
absent, not faked.

Checks without MuJoCo (:func:`~snake_trex.envs.task_ids.check_task_id`, used by params
validation) and at construction (:func:`make_task_env`) raise :class:`TaskError`
naming the task; the commands turn it into one line, exit 2, where they make their
environments. :func:`check_x_position` applies construction's x-position rule to the
task's class alone, for environments made in other processes (SB3's ``SubprocVecEnv``),
whose errors would not reach the caller.

**The time feature** (``env.time_feature``, issue 28): sb3-contrib's
``TimeFeatureWrapper`` appends the remaining fraction of the episode, 1 - t / T (T the
task's time limit), to a standard task's observation, as rl-baselines3-zoo's PPO
settings for Swimmer have it (its gamma 0.9999 needs the time to be observable). Only
the policies see it: the demonstrator, the agents and the controls train with it, and
every roll-out or evaluation of their checkpoints runs in the same wrapped environment.
What is *recorded* (the trajectories' states) and what the reward nets score is the
task's own observation, the time feature dropped (:func:`task_observation`): T-REX's
nets saw the task's observation, and a net that saw the time could rank snippets by
when they were cut. The snake takes no time feature (params validation refuses it).
"""

from __future__ import annotations

import inspect
from typing import Any

import gymnasium as gym
import numpy as np

from snake_trex.envs.task_ids import (
    SNAKE,
    SNAKE_MONITOR_KEYWORDS,
    TASK_MONITOR_KEYWORDS,
    TaskError,
    check_task_id,
    is_snake,
    monitor_keywords,
)

__all__ = [
    "SNAKE",
    "SNAKE_MONITOR_KEYWORDS",
    "TASK_MONITOR_KEYWORDS",
    "TaskError",
    "XDistance",
    "check_task_id",
    "check_x_position",
    "has_time_feature",
    "is_snake",
    "make_task_env",
    "monitor_keywords",
    "task_observation",
    "task_shapes",
]


X_OPTION = "exclude_current_positions_from_observation"
"""The option of the Gymnasium tasks whose root joint starts with an x position."""


def _has_x_position(env_class: type) -> bool:
    """Whether a Gymnasium MuJoCo task's class has an x position (``qpos[0]``): locomotion
    tasks take :data:`X_OPTION` to leave it out of the observation; tasks without one
    (Reacher, Pusher, the pendulums) do not take it."""
    return X_OPTION in inspect.signature(env_class.__init__).parameters


def check_x_position(task: str) -> None:
    """TaskError unless ``task`` is the snake or a Gymnasium MuJoCo task with an x
    position (:class:`XDistance`'s rule), read from the task's class: no env is made."""
    check_task_id(task)
    if is_snake(task):
        return
    from gymnasium.envs.registration import load_env_creator

    if not _has_x_position(load_env_creator(gym.envs.registry[task].entry_point)):
        raise TaskError(f"task {task!r} has no x position")


class XDistance(gym.Wrapper):
    """Adds the step's x displacement of the torso (``distance``) to a MuJoCo task's info.

    The root joint's first coordinate ``qpos[0]`` is the x position of locomotion tasks
    (HalfCheetah, Hopper, Walker2d, Ant, ...), the tasks that take :data:`X_OPTION`;
    tasks without an x position (Reacher, pendulums) raise TaskError.
    """

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        base = env.unwrapped
        if not hasattr(base, "data") or not _has_x_position(type(base)):
            task = env.spec.id if env.spec else type(base).__name__
            raise TaskError(f"task {task!r} has no x position")
        self._data = base.data
        self._episode_distance = 0.0

    def x_position(self) -> float:
        return float(self._data.qpos[0])

    def pose(self) -> tuple[float, float, float]:
        """(x, nan, nan): a standard task has an x position, no y or heading here."""
        return (self.x_position(), float("nan"), float("nan"))

    def reset(self, **kwargs: Any) -> tuple[np.ndarray, dict[str, Any]]:
        self._episode_distance = 0.0
        return self.env.reset(**kwargs)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        before = self.x_position()
        obs, reward, terminated, truncated, info = self.env.step(action)
        distance = self.x_position() - before
        self._episode_distance += distance
        info["distance"] = distance
        if terminated or truncated:
            info["episode_distance"] = self._episode_distance
        return obs, float(reward), terminated, truncated, info


def make_task_env(task: str = SNAKE, time_feature: bool = False, **kwargs: Any) -> gym.Env:
    """The environment of ``task``: the snake with ``kwargs`` (section 2.4), or the
    Gymnasium task ``gymnasium.make(task)`` (no kwargs) with :class:`XDistance`, and with
    ``time_feature`` sb3-contrib's ``TimeFeatureWrapper`` inside it (module docstring)."""
    if is_snake(task):
        if time_feature:
            raise TaskError("task 'snake' takes no time feature")
        from snake_trex.envs.snake import PlanarSnakeEnv

        return PlanarSnakeEnv(**kwargs)
    check_task_id(task)
    if kwargs:
        raise TaskError(f"task {task!r} takes no environment options, got {sorted(kwargs)}")
    env = gym.make(task)
    if time_feature:
        from sb3_contrib.common.wrappers import TimeFeatureWrapper

        # its T: the task's own time limit (env.spec.max_episode_steps, 1000 for MuJoCo)
        env = TimeFeatureWrapper(env)
    return XDistance(env)


def has_time_feature(env: gym.Env) -> bool:
    """Whether ``env`` (any wrapper of it) appends sb3-contrib's time feature."""
    from sb3_contrib.common.wrappers import TimeFeatureWrapper
    from stable_baselines3.common.env_util import is_wrapped

    return is_wrapped(env, TimeFeatureWrapper)


def task_observation(observations: np.ndarray, time_feature: bool) -> np.ndarray:
    """The task's own observation(s) of a (batch of) observation(s): with the time
    feature, its last entry (where ``TimeFeatureWrapper`` appends it) dropped."""
    return observations[..., :-1] if time_feature else observations


def task_shapes(
    task: str, time_feature: bool = False, **kwargs: Any
) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """Observation and action shapes of ``task``: the task's own observation, what its
    trajectories record and its reward nets read, whether or not its policies see the
    time feature (``time_feature`` is checked, not added)."""
    if time_feature and is_snake(task):
        raise TaskError("task 'snake' takes no time feature")
    env = make_task_env(task, **kwargs)
    try:
        return tuple(env.observation_space.shape), tuple(env.action_space.shape)
    finally:
        env.close()
