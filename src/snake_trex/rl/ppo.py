"""PPO set-up shared by the demonstrator (table A.1) and the learned-reward agents (A.2).

The thesis ran OpenAI baselines' PPO1 with the hyperparameters of tables A.1/A.2. Their
stable-baselines3 equivalents (every name of the tables, and what PPO1 did implicitly):

====================== ================================= =================================
A.1 / A.2 name          value                             SB3 argument
====================== ================================= =================================
max_timesteps           1.5 M (A.1) / 1 M (A.2)           ``learn(total_timesteps=...)``
timesteps_per_actorbatch 2048                             ``n_steps * n_envs`` (2048 total)
clip_param              0.2                               ``clip_range`` (annealed, below)
entcoeff                0.0                               ``ent_coef=0.0``
optim_epochs            10                                ``n_epochs=10``
optim_stepsize          3e-4                              ``learning_rate`` (annealed)
optim_batchsize         64                                ``batch_size=64``
gamma                   0.99                              ``gamma=0.99``
lam                     0.95                              ``gae_lambda=0.95``
schedule                linear                            both ``learning_rate`` and
                                                          ``clip_range`` are callables
                                                          ``value * progress_remaining``:
                                                          PPO1's ``cur_lrmult`` scaled both
(PPO1 MlpPolicy)        2 x 64 tanh, separate pi / vf      ``net_arch=dict(pi=[64,64],
                                                          vf=[64,64])``, ``activation_fn=Tanh``
(PPO1 ob_rms)           running mean/std of observations,  ``VecNormalize(norm_obs=True,
                        clipped to +-5                     norm_reward=False, clip_obs=5)``
====================== ================================= =================================

Choices the tables are silent on (SB3 defaults unless stated): ``vf_coef`` 0.5,
``max_grad_norm`` 0.5, advantages normalised per minibatch (PPO1: per batch), and the
initial log standard deviation of the Gaussian policy ``log_std_init`` from params (0,
std 1.0 as PPO1's, by the declared rule of docs/rl.md, "The initial std"; std 0.37 before,
kept as ``params/initial_std_0.37.yaml``).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any, Literal

import gymnasium as gym
import threadpoolctl
import torch
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import SubprocVecEnv, VecEnv

from snake_trex.envs.curriculum import CurriculumWrapper, TargetVelocityCurriculum
from snake_trex.envs.tasks import SNAKE, check_x_position, make_task_env, monitor_keywords
from snake_trex.rl.ppo_config import ALLOWED_N_ENVS, PPOConfig
from snake_trex.rl.ppo_update import LeanPPO
from snake_trex.rl.vec_env import LeanDummyVecEnv

__all__ = ["ALLOWED_N_ENVS", "MONITOR_KEYWORDS", "PPOConfig", "make_ppo", "make_vec_env"]

MONITOR_KEYWORDS = monitor_keywords(SNAKE)
"""Info keys of the snake's last step that ``Monitor`` copies into its episode record."""


def _schedule(value: float, kind: str) -> float | Callable[[float], float]:
    if kind == "constant":
        return value
    return functools.partial(_linear, value)


def _linear(value: float, progress_remaining: float) -> float:
    """PPO1's linear schedule: value * (1 - t / T); SB3 passes progress_remaining = 1 - t/T."""
    return value * progress_remaining


def _make_env(
    rank: int,
    n_envs: int,
    env_kwargs: dict[str, Any],
    curriculum: TargetVelocityCurriculum | None,
) -> gym.Env:
    """One environment of ``env_kwargs["task"]`` (default: the snake), in a ``Monitor``."""
    kwargs = dict(env_kwargs)
    task = kwargs.pop("task", SNAKE)
    env: gym.Env = make_task_env(task, **kwargs)
    if curriculum is not None:
        env = CurriculumWrapper(env, curriculum, rank=rank, n_envs=n_envs)
    return Monitor(env, info_keywords=monitor_keywords(task))


def make_vec_env(
    n_envs: int,
    env_kwargs: dict[str, Any] | None = None,
    curriculum: TargetVelocityCurriculum | None = None,
    vec_env: Literal["dummy", "threads", "subproc"] = "dummy",
) -> VecEnv:
    """``n_envs`` environments of ``env_kwargs["task"]`` (the snake by default), each in a
    ``Monitor``, stepped together (a curriculum is the snake's only).

    ``dummy``: one after the other in this process (:class:`LeanDummyVecEnv`, SB3's
    ``DummyVecEnv`` without its per-step deep copy); ``threads``: the same with the
    second half of the snakes' physics in a worker thread (same results, both cores
    for a stage that runs alone); ``subproc``: SB3's ``SubprocVecEnv``. Seeding is left to
    the algorithm (SB3 seeds copy i with ``seed + i``).
    """
    fns = [
        functools.partial(_make_env, rank, n_envs, dict(env_kwargs or {}), curriculum)
        for rank in range(n_envs)
    ]
    if vec_env == "subproc":
        # the workers make the environments; a TaskError there ends a worker with a
        # traceback instead of reaching the caller: check the task here, without an env
        check_x_position(dict(env_kwargs or {}).get("task", SNAKE))
        return SubprocVecEnv(fns, start_method="forkserver")
    return LeanDummyVecEnv(fns, threads=2 if vec_env == "threads" else 1)


def make_ppo(env: VecEnv, config: PPOConfig, seed: int) -> LeanPPO:
    """A PPO agent with ``config``'s hyperparameters, update and inference, on the CPU, seeded."""
    torch.set_num_threads(1)
    threadpoolctl.threadpool_limits(1, user_api="blas")  # the numpy update's matmuls
    return LeanPPO(
        "MlpPolicy",
        env,
        learning_rate=_schedule(config.learning_rate, config.schedule),
        n_steps=config.n_steps,
        batch_size=config.batch_size,
        n_epochs=config.n_epochs,
        gamma=config.gamma,
        gae_lambda=config.gae_lambda,
        clip_range=_schedule(config.clip_range, config.schedule),
        ent_coef=config.ent_coef,
        vf_coef=config.vf_coef,
        max_grad_norm=config.max_grad_norm,
        policy_kwargs={
            "net_arch": {"pi": list(config.net_arch), "vf": list(config.net_arch)},
            "activation_fn": torch.nn.Tanh,
            "log_std_init": config.log_std_init,
        },
        seed=seed,
        device="cpu",
        verbose=0,
        update=config.update,
        inference=config.inference,
    )
