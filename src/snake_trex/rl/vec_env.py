"""The snakes of one PPO stage stepped together: SB3's ``DummyVecEnv`` without its copies.

SB3's ``DummyVecEnv.step_wait`` returns ``deepcopy(self.buf_infos)``: a recursive copy of
eight info dicts every control step, about 7 % of a ``policy`` stage's PPO iteration
(``benchmarks/ppo_profile.py``). The copy protects nothing here: every environment's
``step`` returns a new info dict (and a new observation array), which ``buf_infos`` only
holds until the next step replaces it, so a new list of the same dicts is returned
instead. Observations, rewards and dones are copied as SB3 does. Everything else
(seeding, resets, terminal observations, ``TimeLimit.truncated``) is SB3's code, and the
results are byte-identical to ``DummyVecEnv`` (``tests/test_vec_env.py``).

``threads=2`` (``vec_env: threads`` in ``params.yaml``) steps the second half of the snakes
in a worker thread while the calling thread steps the first half. MuJoCo's ``mj_step``
releases the GIL, so a stage that has the machine to itself uses both cores for its
physics; each snake is its own simulation, so the results are the same bytes as with one
thread.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import gymnasium as gym
from stable_baselines3.common.vec_env import DummyVecEnv
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn

__all__ = ["LeanDummyVecEnv"]


class LeanDummyVecEnv(DummyVecEnv):
    """``DummyVecEnv`` that returns the step's info dicts uncopied (and may use 2 threads)."""

    def __init__(self, env_fns: Sequence[Callable[[], gym.Env]], threads: int = 1) -> None:
        if threads not in (1, 2):
            raise ValueError(f"threads: expected 1 or 2, got {threads!r}")
        super().__init__(list(env_fns))
        self.threads = threads
        self._split = self.num_envs // 2 if threads == 2 and self.num_envs > 1 else self.num_envs
        self._pool: ThreadPoolExecutor | None = None

    def _step_envs(self, start: int, stop: int) -> None:
        """SB3's ``DummyVecEnv.step_wait`` loop for environments ``start..stop-1``."""
        for env_idx in range(start, stop):
            obs, self.buf_rews[env_idx], terminated, truncated, info = self.envs[env_idx].step(
                self.actions[env_idx]
            )
            self.buf_infos[env_idx] = info
            self.buf_dones[env_idx] = terminated or truncated
            info["TimeLimit.truncated"] = truncated and not terminated
            if self.buf_dones[env_idx]:
                info["terminal_observation"] = obs
                obs, self.reset_infos[env_idx] = self.envs[env_idx].reset()
            self._save_obs(env_idx, obs)

    def step_wait(self) -> VecEnvStepReturn:
        if self._split < self.num_envs:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(1, thread_name_prefix="snake-physics")
            second = self._pool.submit(self._step_envs, self._split, self.num_envs)
            self._step_envs(0, self._split)
            second.result()
        else:
            self._step_envs(0, self.num_envs)
        infos: list[dict[str, Any]] = list(self.buf_infos)
        return self._obs_from_buf(), self.buf_rews.copy(), self.buf_dones.copy(), infos

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None
        super().close()
