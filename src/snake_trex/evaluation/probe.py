"""The reward probe: what does R̂ prefer, before and after RL? (docs/rl.md)

Every reward net scores a fixed set of Λ-step behaviours with ĝ = Σ_t r̂(s_t)
(section 4.3, eq. 5.3a), reported beside each behaviour's distance Σ d and ground-truth
return Σ r (eq. 2.30a):

* ``zero_action``: the snake holds all servos at 0 and stands still;
* ``action_noise``: Gaussian actions at the agents' initial std (``policy.log_std_init``);
* ``gait_forward`` / ``gait_reversed``: the serpenoid gait equation and the same wave
  run backwards (omega negated), i.e. the same vigour in both directions;
* ``demos_early`` / ``demos_middle`` / ``demos_late`` / ``demo_best``: the first,
  middle and last tenth of the training demonstrations (by checkpoint) and the one with
  the highest ground-truth return;
* ``agent:<name>``: each agent's own evaluation episode (mean action, first evaluation
  seed), i.e. what RL made of R̂.

Every behaviour is recorded with its steps (actions, start state), so nets of any
``reward_net.inputs`` score it as they read the demonstrations.

A net that orders these like the ground truth (forward gait and late demonstrations
above standstill, noise and the reversed gait) is one an agent can learn locomotion
from; one that ranks standing still first is not, however good its NDCG.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from snake_trex.envs.gait import GaitController, GaitParameters
from snake_trex.envs.snake import PlanarSnakeEnv
from snake_trex.preference.trajectories import Trajectory

PROBE_COLUMNS = (
    "net",
    "behaviour",
    "n_trajectories",
    "g_hat",
    "distance",
    "ground_truth_return",
    "power_reward",
)


def play(
    env: PlanarSnakeEnv,
    act: Callable[[np.ndarray, int], np.ndarray],
    steps: int,
    target_velocity: float,
    seed: int,
) -> Trajectory:
    """One episode of ``act(observation, step)``, recorded like a demonstration (4.1), with
    its steps (the actions, the start state: every ``reward_net.inputs`` can score it)."""
    env.episode_length = steps
    obs, _ = env.reset(seed=seed, options={"target_velocity": target_velocity})
    start = np.asarray(obs, dtype=np.float32)[None]
    states = np.empty((steps, obs.shape[0]), dtype=np.float32)
    actions = np.empty((steps, *env.action_space.shape), dtype=np.float32)
    distance, reward, power = np.empty(steps), np.empty(steps), np.empty(steps)
    for k in range(steps):
        action = act(obs, k)  # the env clips it; recorded as it acts
        actions[k] = np.clip(action, env.action_space.low, env.action_space.high)
        obs, r, _, _, info = env.step(action)
        states[k], distance[k], reward[k], power[k] = obs, info["distance"], r, info["reward_power"]
    first = np.zeros(steps, dtype=bool)
    first[0] = True
    return Trajectory(
        states, distance, reward, power, 0, actions=actions, episode_start=first, start_states=start
    )


def fixed_behaviours(
    env: PlanarSnakeEnv, steps: int, target_velocity: float, noise_std: float, seed: int
) -> dict[str, Trajectory]:
    """The hand-made behaviours of the probe, each one seeded episode."""
    rng = np.random.default_rng(seed)
    zeros = np.zeros(env.action_space.shape, dtype=np.float32)
    forward = GaitController()
    p = GaitParameters()
    reverse = GaitController(GaitParameters(p.lambda_deg, p.alpha_deg, -p.omega, p.y))

    def gait(controller: GaitController) -> Callable[[np.ndarray, int], np.ndarray]:
        return lambda obs, k: controller.act(obs, k * env.dt)

    def noise(obs: np.ndarray, k: int) -> np.ndarray:
        return (noise_std * rng.standard_normal(zeros.shape)).astype(np.float32)

    return {
        "zero_action": play(env, lambda obs, k: zeros, steps, target_velocity, seed),
        "action_noise": play(env, noise, steps, target_velocity, seed),
        "gait_forward": play(env, gait(forward), steps, target_velocity, seed),
        "gait_reversed": play(env, gait(reverse), steps, target_velocity, seed),
    }


def demonstration_groups(train: Sequence[Trajectory]) -> dict[str, list[Trajectory]]:
    """First, middle and last tenth of the training demonstrations, and the best one."""
    ordered = sorted(train, key=lambda t: t.timestep)
    n = len(ordered)
    if n == 0:
        raise ValueError("train: need at least one training demonstration")
    tenth = max(1, math.ceil(n / 10))
    mid = max(0, n // 2 - tenth // 2)
    best = max(ordered, key=lambda t: t.cumulative_reward)
    return {
        "demos_early": ordered[:tenth],
        "demos_middle": ordered[mid : mid + tenth],
        "demos_late": ordered[-tenth:],
        "demo_best": [best],
    }


@dataclass(frozen=True)
class ProbeRow:
    """ĝ of one net on one behaviour (mean over the behaviour's trajectories)."""

    net: str
    behaviour: str
    n_trajectories: int
    g_hat: float
    distance: float
    ground_truth_return: float
    power_reward: float


def probe_rows(
    scorers: Mapping[str, Callable[[Sequence[Trajectory]], np.ndarray]],
    behaviours: Mapping[str, Sequence[Trajectory]],
) -> list[ProbeRow]:
    """Score every behaviour with every net; ``scorer(trajectories) -> ĝ (N,)`` (e.g.
    :func:`~snake_trex.preference.prefnet.predict_returns`, which reads each trajectory
    as the net's inputs)."""
    rows = []
    for name, score in scorers.items():
        for behaviour, trajs in behaviours.items():
            g_hat = np.asarray(score(list(trajs)), dtype=float)
            rows.append(
                ProbeRow(
                    net=name,
                    behaviour=behaviour,
                    n_trajectories=len(trajs),
                    g_hat=float(g_hat.mean()),
                    distance=float(np.mean([t.cumulative_distance for t in trajs])),
                    ground_truth_return=float(np.mean([t.cumulative_reward for t in trajs])),
                    power_reward=float(np.mean([t.cumulative_power_reward for t in trajs])),
                )
            )
    return rows


def format_probe(rows: Sequence[ProbeRow]) -> str:
    """The probe as CSV text (one row per net and behaviour)."""
    lines = [",".join(PROBE_COLUMNS)]
    for r in rows:
        lines.append(
            f"{r.net},{r.behaviour},{r.n_trajectories},{r.g_hat:.6g},{r.distance:.6g},"
            f"{r.ground_truth_return:.6g},{r.power_reward:.6g}"
        )
    return "\n".join(lines) + "\n"
