"""A PPO checkpoint's Gaussian policy as plain numpy, for fast, explicitly seeded roll-outs.

SB3's ``model.predict`` costs a torch call per step and samples with torch's global
generator. The demonstrator's actor is tiny (27 -> 64 -> 64 -> 8, tanh), so the
roll-outs of section 4.1 run it in numpy: the same observation normalisation
(``VecNormalize``), the same mean action, and sampling ``mean + std * z`` with ``z`` from
a ``numpy.random.Generator``. Actions are clipped to the action space as SB3 does.
Equality with ``model.predict(deterministic=True)`` is tested.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

_ACTIVATIONS = {torch.nn.Tanh: np.tanh, torch.nn.ReLU: lambda x: np.maximum(x, 0.0)}


@dataclass(frozen=True)
class NumpyGaussianActor:
    """Observation normalisation + MLP mean + state-independent log std."""

    obs_mean: np.ndarray
    obs_std: np.ndarray
    clip_obs: float
    weights: tuple[np.ndarray, ...]
    biases: tuple[np.ndarray, ...]
    activation: str
    std: np.ndarray
    low: np.ndarray
    high: np.ndarray

    @classmethod
    def from_sb3(cls, model: PPO, vec_normalize: VecNormalize | None) -> NumpyGaussianActor:
        policy = model.policy
        layers = [m for m in policy.mlp_extractor.policy_net if isinstance(m, torch.nn.Linear)]
        acts = {type(m) for m in policy.mlp_extractor.policy_net} - {torch.nn.Linear}
        if len(acts) != 1 or next(iter(acts)) not in _ACTIVATIONS:
            raise ValueError(f"policy: unsupported actor activations {acts}")
        layers.append(policy.action_net)
        with torch.no_grad():
            weights = tuple(layer.weight.double().numpy().T.copy() for layer in layers)
            biases = tuple(layer.bias.double().numpy().copy() for layer in layers)
            std = torch.exp(policy.log_std).double().numpy().copy()
        dim = weights[0].shape[0]
        if vec_normalize is not None and vec_normalize.norm_obs:
            rms = vec_normalize.obs_rms
            mean = np.asarray(rms.mean, dtype=np.float64)
            obs_std = np.sqrt(np.asarray(rms.var, dtype=np.float64) + vec_normalize.epsilon)
            clip = float(vec_normalize.clip_obs)
        else:
            mean, obs_std, clip = np.zeros(dim), np.ones(dim), np.inf
        space = model.action_space
        return cls(
            obs_mean=mean,
            obs_std=obs_std,
            clip_obs=clip,
            weights=weights,
            biases=biases,
            activation=next(iter(acts)).__name__,
            std=std,
            low=np.asarray(space.low, dtype=np.float64),
            high=np.asarray(space.high, dtype=np.float64),
        )

    def mean_action(self, observation: np.ndarray) -> np.ndarray:
        x = np.clip((observation - self.obs_mean) / self.obs_std, -self.clip_obs, self.clip_obs)
        act = np.tanh if self.activation == "Tanh" else _ACTIVATIONS[torch.nn.ReLU]
        for w, b in zip(self.weights[:-1], self.biases[:-1], strict=True):
            x = act(x @ w + b)
        return x @ self.weights[-1] + self.biases[-1]

    def act(self, observation: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
        """The clipped action: the mean if ``rng`` is None, else a Gaussian sample."""
        action = self.mean_action(observation)
        if rng is not None:
            action = action + self.std * rng.standard_normal(action.shape)
        return np.clip(action, self.low, self.high)
