"""PPO on the learned reward (sections 4.4, 5.2, table A.2) and its evaluation.

Each agent a is trained for table A.2's 1 M timesteps on one learned reward net. The
environment runs at one fixed target velocity, the one the demonstrations were rolled
out at: the target velocity is part of the state (index 26), and R̂ has only ever seen
that value. After training the agent produces one Λ-step trajectory; its cumulative
distance ĝ^d and cumulative power reward ĝ^{r_p} are the cells of tables 5.3 / 5.4, and
its ground-truth return is kept too.

Outputs are written atomically; an interrupted training restarts cleanly.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import torch
from stable_baselines3.common.vec_env import VecNormalize

from snake_trex.envs.snake import PlanarSnakeEnv
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.checkpoints import Checkpoint, load_checkpoint, save_checkpoint
from snake_trex.rl.ppo import PPOConfig, make_ppo, make_vec_env
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.rl.rollout import RolloutSettings, rollout

log = logging.getLogger(__name__)

MIN_DISTANCE = 1.0  # section 5: nets whose policy moved the snake < 1 m are dropped


def make_learned_reward_env(
    reward_net: torch.nn.Module,
    config: PPOConfig,
    target_velocity: float,
    normalize_reward: bool = True,
    env_kwargs: dict | None = None,
) -> VecNormalize:
    """Snakes at a fixed target velocity, reward replaced by R̂, observations normalised.

    ``normalize_reward`` divides R̂ by a running std of the discounted return and
    clips to +-10, as T-REX did (SB3 ``VecNormalize``'s reward normalisation).
    """
    kwargs = {**(env_kwargs or {}), "target_velocity": target_velocity}
    venv = LearnedRewardVecEnv(
        make_vec_env(config.n_envs, kwargs, None, config.vec_env), reward_net
    )
    return VecNormalize(
        venv,
        norm_obs=True,
        norm_reward=normalize_reward,
        clip_obs=config.clip_obs,
        clip_reward=10.0,
        gamma=config.gamma,
    )


def train_policy(
    reward_net: torch.nn.Module,
    config: PPOConfig,
    seed: int,
    out_dir: Path,
    target_velocity: float,
    normalize_reward: bool = True,
    env_kwargs: dict | None = None,
    progress: bool = False,
) -> Checkpoint:
    """Train one agent on R̂ and save it as a checkpoint (model + VecNormalize) in ``out_dir``."""
    env = make_learned_reward_env(reward_net, config, target_velocity, normalize_reward, env_kwargs)
    model = make_ppo(env, config, seed)
    log.info("agent seed %d: %d timesteps on the learned reward", seed, config.total_timesteps)
    start = time.perf_counter()
    model.learn(total_timesteps=config.total_timesteps, progress_bar=progress)
    log.info("agent seed %d: trained in %.0f s", seed, time.perf_counter() - start)
    out_dir.mkdir(parents=True, exist_ok=True)
    ckpt = save_checkpoint(model, env, out_dir, model.num_timesteps)
    env.close()
    return ckpt


@dataclass(frozen=True)
class PolicyEvaluation:
    """One agent's evaluation trajectory, summed (section 5.2)."""

    distance: float
    power_reward: float
    ground_truth_return: float
    kept: bool

    def to_dict(self) -> dict[str, float | bool]:
        return asdict(self)


def evaluate_policy(
    ckpt: Checkpoint,
    settings: RolloutSettings,
    env_kwargs: dict | None = None,
    min_distance: float = MIN_DISTANCE,
) -> PolicyEvaluation:
    """Roll the agent out for one Λ-step episode; ĝ^d, ĝ^{r_p} and the true return."""
    model, vec_normalize = load_checkpoint(ckpt)
    actor = NumpyGaussianActor.from_sb3(model, vec_normalize)
    env = PlanarSnakeEnv(**(env_kwargs or {}))
    traj = rollout(actor, env, settings, ckpt.timestep, settings.seed)
    return PolicyEvaluation(
        distance=traj.cumulative_distance,
        power_reward=traj.cumulative_power_reward,
        ground_truth_return=traj.cumulative_reward,
        kept=traj.cumulative_distance >= min_distance,
    )


def net_for_agent(agent: int, net_seeds: Sequence[int]) -> int:
    """Default assignment of reward nets to agents: agent a trains on net seed a mod 3."""
    if not net_seeds:
        raise ValueError("net_seeds: need at least one reward-net seed")
    return list(net_seeds)[agent % len(net_seeds)]
