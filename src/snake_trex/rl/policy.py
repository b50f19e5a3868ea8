"""PPO on the learned reward (sections 4.4, 5.2, table A.2) and its evaluation.

Each agent a is trained for table A.2's 1 M timesteps on a learned reward
(:class:`~snake_trex.rl.learned_reward.LearnedReward`: one net as in the thesis, or the
study's ensembles and bounds). The environment runs at one fixed target velocity, the
one the demonstrations were rolled out at: the target velocity is part of the state
(index 26), and R̂ has only ever seen that value. The same code trains the controls:
``reward=None`` trains on the ground-truth reward, ``total_timesteps=0`` gives an
untrained agent.

After training, the agent is evaluated over Λ-step episodes under two protocols
(:func:`evaluate_agent`): its mean action, and sampled actions, each over several seeds.
ĝ^d and ĝ^{r_p} of one protocol (``policy.table_protocol``) fill tables 5.3 / 5.4; the
other is reported beside it. Each episode also records the x / y displacement and the
final yaw, so "moved backwards", "turned away" and "stood still" can be told apart.

Outputs are written atomically; an interrupted training restarts cleanly.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass, replace
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.vec_env import VecNormalize

from snake_trex.envs.tasks import make_task_env
from snake_trex.preference.trajectories import Trajectory
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.checkpoints import Checkpoint, load_checkpoint, save_checkpoint
from snake_trex.rl.curves import LearningCurveCallback
from snake_trex.rl.learned_reward import LearnedReward
from snake_trex.rl.ppo import PPOConfig, make_ppo, make_vec_env
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.rl.rollout import RolloutSettings, rollout

log = logging.getLogger(__name__)

MIN_DISTANCE = 1.0  # section 5: nets whose policy moved the snake < 1 m are dropped


def make_learned_reward_env(
    reward: torch.nn.Module | LearnedReward | None,
    config: PPOConfig,
    target_velocity: float | None,
    normalize_reward: bool = True,
    env_kwargs: dict | None = None,
) -> VecNormalize:
    """Environments of ``env_kwargs["task"]`` (snakes at a fixed target velocity; a
    standard task has none: None), reward replaced by R̂, observations normalised.

    ``reward=None`` keeps the ground-truth reward (the control agent). ``normalize_reward``
    divides the reward by a running std of the discounted return and clips to +-10, as
    T-REX did (SB3 ``VecNormalize``'s reward normalisation).
    """
    kwargs = dict(env_kwargs or {})
    if target_velocity is not None:
        kwargs["target_velocity"] = target_velocity
    venv = make_vec_env(config.n_envs, kwargs, None, config.vec_env)
    if reward is not None:
        venv = LearnedRewardVecEnv(venv, reward)
    return VecNormalize(
        venv,
        norm_obs=True,
        norm_reward=normalize_reward,
        clip_obs=config.clip_obs,
        clip_reward=10.0,
        gamma=config.gamma,
    )


def train_policy(
    reward: torch.nn.Module | LearnedReward | None,
    config: PPOConfig,
    seed: int,
    out_dir: Path,
    target_velocity: float | None,
    normalize_reward: bool = True,
    env_kwargs: dict | None = None,
    progress: bool = False,
    curve_path: Path | None = None,
    total_timesteps: int | None = None,
    callbacks: Sequence[BaseCallback] = (),
) -> Checkpoint:
    """Train one agent and save it as a checkpoint (model + VecNormalize) in ``out_dir``.

    ``reward`` is R̂ (a net or a :class:`LearnedReward`), or None for the ground-truth
    reward. ``total_timesteps`` overrides ``config.total_timesteps`` (0: untrained). The
    learning curve goes to ``curve_path``; ``callbacks`` run beside it (the relabelling
    rounds of :mod:`snake_trex.rl.relabel`).
    """
    steps = config.total_timesteps if total_timesteps is None else total_timesteps
    env = make_learned_reward_env(reward, config, target_velocity, normalize_reward, env_kwargs)
    model = make_ppo(env, config, seed)
    what = "the ground-truth reward" if reward is None else "the learned reward"
    label = f"agent seed {seed}"
    log.info("%s: %d timesteps on %s", label, steps, what)
    curve = LearningCurveCallback(curve_path, max(steps, 1), label)
    start = time.perf_counter()
    if steps > 0:
        callback = CallbackList([curve, *callbacks]) if callbacks else curve
        model.learn(total_timesteps=steps, callback=callback, progress_bar=progress)
    log.info("%s: trained in %.0f s", label, time.perf_counter() - start)
    out_dir.mkdir(parents=True, exist_ok=True)
    ckpt = save_checkpoint(model, env, out_dir, model.num_timesteps)
    curve.save()
    env.close()
    return ckpt


PROTOCOLS = ("mean_action", "sampled")
"""Evaluation protocols: the Gaussian's mean action, or actions sampled from it."""


@dataclass(frozen=True)
class EpisodeResult:
    """One evaluation episode of Λ steps (section 5.2) and where the snake ended up.

    The measures are those of the roll-out's first episode (:mod:`snake_trex.rl.rollout`
    goes on after an early termination): ``steps`` is its length (Λ unless the task
    terminated, e.g. a Hopper fell), ``terminations`` counts the falls within Λ steps.
    For a standard task ``distance`` and ``dx`` are the torso's x displacement over the
    episode, and the snake's ``power_reward``, ``dy`` and ``final_yaw`` are None.
    """

    seed: int
    distance: float
    power_reward: float | None
    ground_truth_return: float
    dx: float
    dy: float | None
    final_yaw: float | None
    steps: int = 0
    terminations: int = 0

    def to_dict(self) -> dict[str, float]:
        return asdict(self)


def summarize_episode(traj: Trajectory, start: tuple, end: tuple, seed: int) -> EpisodeResult:
    """ĝ^d, ĝ^{r_p}, the true return and the displacement of one episode."""
    planar = not math.isnan(end[1])  # the snake's pose has y and a heading
    return EpisodeResult(
        seed=seed,
        distance=traj.cumulative_distance,
        power_reward=traj.cumulative_power_reward,
        ground_truth_return=traj.cumulative_reward,
        dx=end[0] - start[0] if planar else traj.cumulative_distance,
        dy=end[1] - start[1] if planar else None,
        final_yaw=math.remainder(end[2], 2 * math.pi) if planar else None,
        steps=traj.episode_length,
        terminations=traj.n_terminations,
    )


def evaluation_episode(
    actor: NumpyGaussianActor,
    env: gym.Env,
    settings: RolloutSettings,
    timestep: int,
    seed: int,
) -> tuple[Trajectory, EpisodeResult]:
    """One Λ-step episode of ``actor`` and its summary (``settings.deterministic``: mean)."""
    env.reset(seed=seed)
    start = env.pose()  # rollout resets with the same seed: the same start pose
    traj = rollout(actor, env, settings, timestep, seed)
    return traj, summarize_episode(traj, start, env.pose(), seed)


def evaluate_agent(
    ckpt: Checkpoint,
    settings: RolloutSettings,
    seeds: Sequence[int],
    env_kwargs: dict | None = None,
) -> dict[str, list[EpisodeResult]]:
    """Each protocol of :data:`PROTOCOLS` over ``seeds``: one episode per seed."""
    if not seeds:
        raise ValueError("seeds: need at least one evaluation seed")
    model, vec_normalize = load_checkpoint(ckpt, env_kwargs=env_kwargs)
    actor = NumpyGaussianActor.from_sb3(model, vec_normalize)
    env = make_task_env(**(env_kwargs or {}))
    results: dict[str, list[EpisodeResult]] = {}
    for protocol in PROTOCOLS:
        proto = replace(settings, deterministic=protocol == "mean_action")
        results[protocol] = [
            evaluation_episode(actor, env, proto, ckpt.timestep, s)[1] for s in seeds
        ]
    return results


def protocol_summary(
    episodes: Sequence[EpisodeResult], min_distance: float = MIN_DISTANCE
) -> dict[str, float]:
    """Mean and population std over episodes of every measured quantity."""
    out: dict[str, float] = {}
    keys = ("distance", "power_reward", "ground_truth_return", "dx", "dy", "final_yaw")
    for key in (*keys, "steps", "terminations"):
        raw = [getattr(e, key) for e in episodes]
        if any(v is None for v in raw):
            continue  # a quantity the task does not have (module docstring of EpisodeResult)
        values = np.array(raw, dtype=float)
        out[f"{key}_mean"] = float(values.mean())
        out[f"{key}_std"] = float(values.std())
    out["n_moved_min_distance"] = int(sum(e.distance >= min_distance for e in episodes))
    return out


def net_for_agent(agent: int, net_seeds: Sequence[int]) -> int:
    """Default assignment of reward nets to agents: agent a trains on net seed a mod 3."""
    if not net_seeds:
        raise ValueError("net_seeds: need at least one reward-net seed")
    return list(net_seeds)[agent % len(net_seeds)]
