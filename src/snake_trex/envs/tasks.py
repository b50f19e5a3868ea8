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
    "is_snake",
    "make_task_env",
    "monitor_keywords",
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


def make_task_env(task: str = SNAKE, **kwargs: Any) -> gym.Env:
    """The environment of ``task``: the snake with ``kwargs`` (section 2.4), or the
    Gymnasium task ``gymnasium.make(task)`` (no kwargs) with :class:`XDistance`."""
    if is_snake(task):
        from snake_trex.envs.snake import PlanarSnakeEnv

        return PlanarSnakeEnv(**kwargs)
    check_task_id(task)
    if kwargs:
        raise TaskError(f"task {task!r} takes no environment options, got {sorted(kwargs)}")
    return XDistance(gym.make(task))


def task_shapes(task: str, **kwargs: Any) -> tuple[tuple[int, ...], tuple[int, ...]]:
    """Observation and action shapes of ``task``."""
    env = make_task_env(task, **kwargs)
    try:
        return tuple(env.observation_space.shape), tuple(env.action_space.shape)
    finally:
        env.close()
