"""PPO throughput on the snake (issue: RL performance), measured in one run.

Three set-ups, each timed over whole PPO iterations (collect 2048 steps + 10 epochs of
updates) after one warm-up iteration, interleaved round-robin so that a change in the
machine's load hits all three alike; the median per set-up is reported:

* ``default-1env``: SB3 defaults on one environment (``PPO("MlpPolicy", env)``; its
  defaults happen to match table A.1's batch of 2048, minibatch 64 and 10 epochs),
  torch's default thread count;
* ``default-1env-1thread``: the same with one torch thread, to separate the two effects;
* ``chosen``: the pipeline's set-up (``params.yaml``): 8 DummyVecEnv snakes, VecNormalize,
  table A.1's settings, one torch thread;
* ``chosen+learned``: the same on the learned reward (PrefNet in the batched wrapper,
  reward normalisation on), as the policy stages run it.

Usage: ``python benchmarks/ppo_speed.py [--iterations 3] [--rounds 3]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import snake_trex  # noqa: F401  (first: the stages' kernel pins, snake_trex._kernels)

# isort: split
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from snake_trex.config import load_params
from snake_trex.envs.snake import PlanarSnakeEnv
from snake_trex.pipeline.provenance import cpu_model
from snake_trex.preference.prefnet import PrefNet
from snake_trex.rl.policy import make_learned_reward_env
from snake_trex.rl.ppo import make_ppo, make_vec_env
from snake_trex.rl.ppo_config import PPOConfig


def build(name: str) -> PPO:
    p = load_params("params.yaml")
    config = PPOConfig.from_section(p.demonstrator)
    if name.startswith("default-1env"):
        return PPO("MlpPolicy", DummyVecEnv([PlanarSnakeEnv]), seed=0, device="cpu")
    if name == "chosen":
        env = VecNormalize(make_vec_env(config.n_envs), norm_reward=False, clip_obs=config.clip_obs)
        return make_ppo(env, config, seed=0)
    torch.manual_seed(0)
    env = make_learned_reward_env(PrefNet(), config, target_velocity=p.rollout.target_velocity)
    return make_ppo(env, config, seed=0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=3, help="PPO iterations per timing")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    names = ["default-1env", "default-1env-1thread", "chosen", "chosen+learned"]
    models = {n: build(n) for n in names}
    for model in models.values():
        model.learn(2048)  # warm-up iteration
    rates: dict[str, list[float]] = {n: [] for n in names}
    for _ in range(args.rounds):
        for name, model in models.items():
            torch.set_num_threads((os.cpu_count() or 1) if name == "default-1env" else 1)
            steps = args.iterations * 2048
            start = time.perf_counter()
            model.learn(steps, reset_num_timesteps=False)
            rates[name].append(steps / (time.perf_counter() - start))
    print(f"machine: {cpu_model()}, {os.cpu_count()} cores; load average {os.getloadavg()}")
    median = {n: statistics.median(r) for n, r in rates.items()}
    for name in names:
        print(
            f"{name:16s} {median[name]:7.0f} timesteps/s  (rounds: "
            + ", ".join(f"{r:.0f}" for r in rates[name])
            + ")"
        )
    for base in ("default-1env", "default-1env-1thread"):
        print(f"chosen / {base}: {median['chosen'] / median[base]:.2f}x")
    overhead = median["chosen"] / median["chosen+learned"] - 1
    print(f"learned-reward cost over chosen: {overhead:+.1%}")


if __name__ == "__main__":
    main()
