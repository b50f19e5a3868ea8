"""The reward wrapper of section 4.4 (figure 4.4): PrefNet's output replaces the reward.

After every vectorised step the wrapper scores the states reached by the step with the
learned reward net R̂, all environments in one batched forward pass, and hands that to
the policy instead of the ground-truth reward. For an environment whose episode just
ended, the state scored is the final observation (SB3 keeps it in
``info["terminal_observation"]``; the observation returned is already the next
episode's first). The ground-truth reward is kept in ``info["ground_truth_reward"]``;
the environment's own ``distance`` and ``reward_power`` stay in ``info``.

Normalising the learned reward (T-REX divided it by a running std of the discounted
return and clipped it to +-10) is SB3's ``VecNormalize(norm_reward=True, clip_reward=10)``
stacked on top of this wrapper: see :func:`snake_trex.rl.policy.make_learned_reward_env`.
"""

from __future__ import annotations

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn


class LearnedRewardVecEnv(VecEnvWrapper):
    """Replace the reward of ``venv`` by ``reward_net(state)`` (per-state scalar)."""

    def __init__(self, venv: VecEnv, reward_net: torch.nn.Module) -> None:
        super().__init__(venv)
        self.reward_net = reward_net.eval()
        for p in self.reward_net.parameters():
            p.requires_grad_(False)
        self._states = np.empty((venv.num_envs, *venv.observation_space.shape), dtype=np.float32)

    def reset(self) -> np.ndarray:
        return self.venv.reset()

    def learned_reward(self, states: np.ndarray) -> np.ndarray:
        """R̂ of a batch of states, shape (n,) float32; one forward pass, no autograd."""
        with torch.inference_mode():
            out = self.reward_net(torch.from_numpy(np.ascontiguousarray(states, np.float32)))
        return out.reshape(len(states)).numpy()

    def step_wait(self) -> VecEnvStepReturn:
        obs, ground_truth, dones, infos = self.venv.step_wait()
        states = self._states
        states[:] = obs
        for i in np.flatnonzero(dones):
            states[i] = infos[i]["terminal_observation"]
        rewards = self.learned_reward(states)
        for info, r in zip(infos, ground_truth, strict=True):
            info["ground_truth_reward"] = float(r)
        return obs, rewards, dones, infos
