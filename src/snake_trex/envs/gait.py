"""The serpenoid gait-equation baseline (Lemke's "equation controller", section 3.1.1).

phi_i(t) = -[b + alpha * (i * y / K + 1 - y) * cos(omega * t - lambda * i)] * (1 - exp(-t))

for joints i = 1..K (K = 8), with b = -heading / 50 a steering offset computed from the
heading angle of the observation (degrees). The amplitude grows linearly from head to
tail by the factor y, and (1 - exp(-t)) ramps the gait in smoothly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from snake_trex.envs.model import CTRL_RANGE, N_JOINTS
from snake_trex.envs.snake import PlanarSnakeEnv

HEADING_INDEX = 16  # observation index of the heading angle (degrees)


@dataclass(frozen=True)
class GaitParameters:
    """The gait equation's parameters; angles in degrees, omega in rad/s."""

    lambda_deg: float = 110.0
    alpha_deg: float = 80.0
    omega: float = 0.75 * math.pi
    y: float = 0.2
    steering_gain: float = 1.0 / 50.0

    def __post_init__(self) -> None:
        for name in ("lambda_deg", "alpha_deg", "omega", "y", "steering_gain"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise ValueError(f"{name}: must be finite, got {value!r}")
        if not 0.0 <= self.y <= 1.0:
            raise ValueError(f"y: must lie in [0, 1], got {self.y!r}")


class GaitController:
    """A policy-like object: ``act(observation, t)`` returns the 8 servo set-points."""

    def __init__(self, params: GaitParameters | None = None) -> None:
        self.params = params or GaitParameters()
        i = np.arange(1, N_JOINTS + 1, dtype=np.float64)
        p = self.params
        self._amplitude = math.radians(p.alpha_deg) * (i * p.y / N_JOINTS + 1.0 - p.y)
        self._phase = math.radians(p.lambda_deg) * i

    def act(self, observation: np.ndarray, t: float) -> np.ndarray:
        """Joint set-points at time ``t`` (seconds since the episode started)."""
        b = -self.params.steering_gain * float(observation[HEADING_INDEX])
        wave = b + self._amplitude * np.cos(self.params.omega * t - self._phase)
        phi = -wave * (1.0 - math.exp(-t))
        return np.clip(phi, -CTRL_RANGE, CTRL_RANGE).astype(np.float32)


@dataclass(frozen=True)
class EpisodeSummary:
    """Totals of one episode: distance (m), mean velocity, mean r_p and the return."""

    distance: float
    mean_velocity: float
    mean_power_reward: float
    episode_return: float
    steps: int


def run_gait_episode(env: PlanarSnakeEnv, controller: GaitController, seed: int) -> EpisodeSummary:
    """Run ``controller`` in ``env`` for one whole episode."""
    obs, _ = env.reset(seed=seed)
    distance = power = ret = 0.0
    steps = 0
    truncated = terminated = False
    while not (truncated or terminated):
        obs, reward, terminated, truncated, info = env.step(controller.act(obs, steps * env.dt))
        distance += info["distance"]
        power += info["reward_power"]
        ret += reward
        steps += 1
    return EpisodeSummary(
        distance=distance,
        mean_velocity=distance / (steps * env.dt),
        mean_power_reward=power / steps,
        episode_return=ret,
        steps=steps,
    )
