"""Target-velocity curriculum of the demonstrator training.

Section 2.4.1 gives the warm-up, 0.1 m/s for the first 100 episodes ("to allow easier
learning by keeping the target constant"), and says the target "increases from 0.05 to
0.25 m/s ... incremented by 0.05 m/s". The *per-episode cycling* through 0.05, 0.10,
..., 0.25 m/s after the warm-up is not in the thesis: it is what the original
environment (the public RL_Snake package of Lemke and Bing) does, and we follow it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import gymnasium as gym
import numpy as np

DEFAULT_CYCLE = (0.05, 0.10, 0.15, 0.20, 0.25)


@dataclass(frozen=True)
class TargetVelocityCurriculum:
    """Maps a (global) episode index to the episode's target velocity in m/s."""

    warmup_episodes: int = 100
    warmup_velocity: float = 0.1
    cycle: Sequence[float] = field(default=DEFAULT_CYCLE)

    def __post_init__(self) -> None:
        if self.warmup_episodes < 0:
            raise ValueError(f"warmup_episodes: must be >= 0, got {self.warmup_episodes}")
        if not self.cycle:
            raise ValueError("cycle: needs at least one target velocity")
        for v in (self.warmup_velocity, *self.cycle):
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"cycle/warmup_velocity: velocities must be >= 0, got {v!r}")

    def __call__(self, episode: int) -> float:
        if episode < 0:
            raise ValueError(f"episode: must be >= 0, got {episode}")
        if episode < self.warmup_episodes:
            return float(self.warmup_velocity)
        return float(self.cycle[(episode - self.warmup_episodes) % len(self.cycle)])


class CurriculumWrapper(gym.Wrapper):
    """Sets each episode's target velocity from a curriculum.

    In a vectorised set-up of ``n_envs`` copies stepping in lock-step (equal-length
    episodes), copy ``rank``'s j-th episode is global episode ``j * n_envs + rank``, so
    the curriculum advances over all copies' episodes as in a single environment, with
    no communication between the copies.
    """

    def __init__(
        self,
        env: gym.Env,
        curriculum: TargetVelocityCurriculum,
        rank: int = 0,
        n_envs: int = 1,
    ) -> None:
        super().__init__(env)
        if not 0 <= rank < n_envs:
            raise ValueError(f"rank: must lie in [0, n_envs={n_envs}), got {rank}")
        self.curriculum = curriculum
        self.rank = rank
        self.n_envs = n_envs
        self.local_episodes = 0

    @property
    def global_episode(self) -> int:
        return self.local_episodes * self.n_envs + self.rank

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        options = dict(options or {})
        options.setdefault("target_velocity", self.curriculum(self.global_episode))
        self.local_episodes += 1
        return self.env.reset(seed=seed, options=options)
