"""Task ids of ``env.task`` and their checks, without MuJoCo (params validation uses them).

``snake`` is the thesis' robot; any other id must be a Gymnasium MuJoCo task in
Gymnasium's registry. :mod:`snake_trex.envs.tasks` makes the environments.
"""

from __future__ import annotations

import gymnasium as gym

SNAKE = "snake"
"""The thesis' snake robot (``PlanarSnakeEnv``)."""

SNAKE_MONITOR_KEYWORDS = ("episode_distance", "episode_power_reward", "target_velocity")
TASK_MONITOR_KEYWORDS = ("episode_distance",)


class TaskError(ValueError):
    """An unknown task id, or a task the pipeline cannot measure (no x position)."""


def is_snake(task: str) -> bool:
    return task == SNAKE


def check_task_id(task: str) -> None:
    """TaskError unless ``task`` is ``snake`` or a Gymnasium MuJoCo id (no MuJoCo import)."""
    if is_snake(task):
        return
    if task not in gym.envs.registry:
        raise TaskError(
            f"unknown task {task!r}: neither 'snake' nor a registered Gymnasium id "
            "(e.g. HalfCheetah-v5, Hopper-v5)"
        )
    entry = gym.envs.registry[task].entry_point
    if not (isinstance(entry, str) and entry.startswith("gymnasium.envs.mujoco")):
        raise TaskError(f"task {task!r} is not a Gymnasium MuJoCo task (entry point {entry})")


def monitor_keywords(task: str) -> tuple[str, ...]:
    """Info keys of an episode's last step that SB3's ``Monitor`` keeps for ``task``."""
    return SNAKE_MONITOR_KEYWORDS if is_snake(task) else TASK_MONITOR_KEYWORDS
