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
(ensembles, bounds, control cost); the actions of the step are passed to it, and the
observations the step began from: the observation the previous step returned (for an
environment whose episode ended there, already the next episode's first) or the one
``reset`` returned. So a net reading the action (``reward_net.inputs:
observation_action``) scores the step's (s', a) and a transition net its (s, s'), as
training cut them from the demonstrations (:mod:`snake_trex.preference.reward_inputs`).
The wrapper checks at construction that the nets' inputs fit the environments'
observation and action sizes.

Environments with the time feature (``env.time_feature``, :mod:`snake_trex.envs.tasks`)
give the policy the task's observation with the remaining time appended; the nets were
trained on the demonstrations' recorded states, the task's own observation without it,
so the wrapper drops the feature from every observation it scores (reached, terminal and
previous alike) and the nets' size is checked against the task's observation.

Normalising the learned reward (T-REX divided it by a running std of the discounted
return and clipped it to +-10) is SB3's ``VecNormalize(norm_reward=True, clip_reward=10)``
stacked on top of this wrapper: see :func:`snake_trex.rl.policy.make_learned_reward_env`.
"""

from __future__ import annotations

import numpy as np
import torch
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn

from snake_trex.envs.tasks import task_observation
from snake_trex.rl.learned_reward import LearnedReward


def _time_feature(venv: VecEnv) -> bool:
    """Whether ``venv``'s environments append the time feature (all or none of them)."""
    from sb3_contrib.common.wrappers import TimeFeatureWrapper

    wrapped = set(venv.env_is_wrapped(TimeFeatureWrapper))
    if len(wrapped) != 1:
        raise ValueError("venv: some environments have the time feature and some do not")
    return wrapped.pop()


class LearnedRewardVecEnv(VecEnvWrapper):
    """Replace the reward of ``venv`` by R̂ of each step (one batched call per step)."""

    def __init__(self, venv: VecEnv, reward: torch.nn.Module | LearnedReward) -> None:
        super().__init__(venv)
        self.reward = reward if isinstance(reward, LearnedReward) else LearnedReward((reward,))
        layout = self.reward.layout
        self.time_feature = _time_feature(venv)
        seen = np.empty(venv.observation_space.shape)  # what the policy sees of a step
        obs_shape = task_observation(seen, self.time_feature).shape  # what the nets read
        action_shape = venv.action_space.shape
        if obs_shape != (layout.obs_dim,) or (
            layout.reads_actions and action_shape != (layout.action_dim,)
        ):
            dropped = " (the time feature dropped)" if self.time_feature else ""
            raise ValueError(
                f"{layout.describe()}, but the environments' observations have shape "
                f"{obs_shape}{dropped} and actions {action_shape}"
            )
        self._states = np.empty((venv.num_envs, *obs_shape), dtype=np.float32)
        self._previous = np.empty_like(self._states)
        self._actions: np.ndarray | None = None
        self._episode_learned = np.zeros(venv.num_envs)

    def reset(self) -> np.ndarray:
        self._episode_learned[:] = 0.0
        obs = self.venv.reset()
        self._previous[:] = task_observation(obs, self.time_feature)
        return obs

    def learned_reward(
        self,
        states: np.ndarray,
        actions: np.ndarray | None = None,
        previous_states: np.ndarray | None = None,
    ) -> np.ndarray:
        """R̂ of a batch of steps, shape (n,) float32; no autograd."""
        return self.reward(states, actions, previous_states)

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions)
        self.venv.step_async(actions)

    def step_wait(self) -> VecEnvStepReturn:
        obs, ground_truth, dones, infos = self.venv.step_wait()
        states = self._states
        timed = self.time_feature
        states[:] = task_observation(obs, timed)
        for i in np.flatnonzero(dones):
            states[i] = task_observation(infos[i]["terminal_observation"], timed)
        rewards = self.learned_reward(states, self._actions, self._previous)
        # the next step begins here (a done env: its reset state)
        self._previous[:] = task_observation(obs, timed)
        self._episode_learned += rewards
        for i, (info, r) in enumerate(zip(infos, ground_truth, strict=True)):
            info["ground_truth_reward"] = float(r)
            if dones[i]:
                info["episode_learned_return"] = float(self._episode_learned[i])
                self._episode_learned[i] = 0.0
        return obs, rewards, dones, infos
