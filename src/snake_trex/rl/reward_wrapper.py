"""The reward wrapper of section 4.4 (figure 4.4): PrefNet's output replaces the reward.

After every vectorised step the wrapper scores the states reached by the step with the
learned reward net R̂, all environments in one batched forward pass, and hands that to
the policy instead of the ground-truth reward. For an environment whose episode just
ended, the state scored is the final observation (SB3 keeps it in
``info["terminal_observation"]``; the observation returned is already the next
episode's first). The ground-truth reward is kept in ``info["ground_truth_reward"]``;
the environment's own ``distance`` and ``reward_power`` stay in ``info``. At an
episode's end ``info["episode_learned_return"]`` holds Σ r̂ of that episode, before
any normalisation (the learning curves log it beside the ground-truth return).

The reward may be one net (the thesis) or a :class:`~snake_trex.rl.learned_reward.LearnedReward`
(ensembles, bounds, control cost); the actions of the step are passed to it.

Normalising the learned reward (T-REX divided it by a running std of the discounted
return and clipped it to +-10) is SB3's ``VecNormalize(norm_reward=True, clip_reward=10)``
stacked on top of this wrapper: see :func:`snake_trex.rl.policy.make_learned_reward_env`.
"""

from __future__ import annotations

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn

from snake_trex.rl.learned_reward import LearnedReward


class LearnedRewardVecEnv(VecEnvWrapper):
    """Replace the reward of ``venv`` by R̂(state) (one batched call per step)."""

    def __init__(self, venv: VecEnv, reward: torch.nn.Module | LearnedReward) -> None:
        super().__init__(venv)
        self.reward = reward if isinstance(reward, LearnedReward) else LearnedReward((reward,))
        self._states = np.empty((venv.num_envs, *venv.observation_space.shape), dtype=np.float32)
        self._actions: np.ndarray | None = None
        self._episode_learned = np.zeros(venv.num_envs)

    def reset(self) -> np.ndarray:
        self._episode_learned[:] = 0.0
        return self.venv.reset()

    def learned_reward(self, states: np.ndarray, actions: np.ndarray | None = None) -> np.ndarray:
        """R̂ of a batch of states, shape (n,) float32; no autograd."""
        return self.reward(states, actions)

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)
        self.venv.step_async(actions)

    def step_wait(self) -> VecEnvStepReturn:
        obs, ground_truth, dones, infos = self.venv.step_wait()
        states = self._states
        states[:] = obs
        for i in np.flatnonzero(dones):
            states[i] = infos[i]["terminal_observation"]
        rewards = self.learned_reward(states, self._actions)
        self._episode_learned += rewards
        for i, (info, r) in enumerate(zip(infos, ground_truth, strict=True)):
            info["ground_truth_reward"] = float(r)
            if dones[i]:
                info["episode_learned_return"] = float(self._episode_learned[i])
                self._episode_learned[i] = 0.0
        return obs, rewards, dones, infos
