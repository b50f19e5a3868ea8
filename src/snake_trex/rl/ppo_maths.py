"""PPO's minibatch update in numpy: the clipped surrogate's gradients, clipping, Adam.

Pure functions on float32 arrays, the arithmetic of one SB3 ``PPO.train`` minibatch
written out (tables A.1/A.2 fix the algorithm; this is another implementation of it),
and the roll-out's forward pass (``inference: numpy``: :func:`mean_action`,
:func:`state_value`, :func:`gaussian_log_prob`):

* policy: a tanh MLP gives the mean μ(s) of a diagonal Gaussian with state-independent
  log standard deviation σ; value: a separate tanh MLP V(s) (PPO1's MlpPolicy);
* log π(a|s) = Σ_j [-(a_j - μ_j)² / (2 e^{2σ_j}) - σ_j - log √(2π)];
* advantages normalised per minibatch, r = exp(log π - log π_old), the clipped surrogate
  L = -mean(min(Â r, Â clip(r, 1 - ε, 1 + ε))) (Schulman et al. 2017, eq. 7), the value
  loss mean((R - V)²), loss = L + c_vf · value loss - c_ent · mean entropy;
* gradients by hand (backpropagation through the two MLPs), the global gradient norm
  clipped to ``max_grad_norm``, then Adam (Kingma and Ba 2015, torch's defaults).

Where two branches of ``min`` are equal the gradient is split between them, as torch
does, so the result matches autograd's. Per minibatch this is 78 numpy calls (and
operators) instead of SB3's several hundred torch dispatches; the numbers agree with
SB3's to float32 rounding (``tests/test_ppo_maths.py``), not bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "AdamState",
    "Layer",
    "PolicyParams",
    "adam_step",
    "clip_grad_norm",
    "gaussian_log_prob",
    "mean_action",
    "state_value",
    "surrogate_gradients",
]

LOG_SQRT_2PI = math.log(math.sqrt(2 * math.pi))


@dataclass(frozen=True)
class Layer:
    """Views of one linear layer's weight (out, in) and bias (out,) in a flat buffer."""

    weight: np.ndarray
    bias: np.ndarray


@dataclass(frozen=True)
class PolicyParams:
    """The actor-critic's parameters (or their gradients) as views of one flat buffer."""

    flat: np.ndarray
    pi_hidden: tuple[Layer, ...]
    mu: Layer
    vf_hidden: tuple[Layer, ...]
    value: Layer
    log_std: np.ndarray


def _hidden_forward(x: np.ndarray, layers: tuple[Layer, ...]) -> list[np.ndarray]:
    out = [x]
    for layer in layers:
        x = np.tanh(x @ layer.weight.T + layer.bias)
        out.append(x)
    return out


def mean_action(params: PolicyParams, obs: np.ndarray) -> np.ndarray:
    """The Gaussian's mean μ(s) for a batch of observations (n, d) -> (n, actions)."""
    return _hidden_forward(obs, params.pi_hidden)[-1] @ params.mu.weight.T + params.mu.bias


def state_value(params: PolicyParams, obs: np.ndarray) -> np.ndarray:
    """The critic's V(s) for a batch of observations (n, d) -> (n,)."""
    hidden = _hidden_forward(obs, params.vf_hidden)[-1]
    return (hidden @ params.value.weight.T + params.value.bias)[:, 0]


def gaussian_log_prob(actions: np.ndarray, mu: np.ndarray, log_std: np.ndarray) -> np.ndarray:
    """log π(a|s) of the diagonal Gaussian, summed over the action's components (module doc).

    Written as torch's ``Normal.log_prob``: -(a - μ)² / (2 σ²) - log σ - log √(2π).
    """
    std = np.exp(log_std)
    diff = actions - mu
    return (-(diff * diff) / (2 * std * std) - log_std - np.float32(LOG_SQRT_2PI)).sum(axis=1)


def _backward(
    d_out: np.ndarray,
    acts: list[np.ndarray],
    hidden: tuple[Layer, ...],
    head: Layer,
    g_hidden: tuple[Layer, ...],
    g_head: Layer,
) -> None:
    """Write the gradients of a linear head on a tanh MLP, given d loss / d output."""
    np.matmul(d_out.T, acts[-1], out=g_head.weight)
    d_out.sum(axis=0, out=g_head.bias)
    d_h = d_out @ head.weight
    for k in range(len(hidden) - 1, -1, -1):
        d_z = d_h * (1.0 - acts[k + 1] * acts[k + 1])
        np.matmul(d_z.T, acts[k], out=g_hidden[k].weight)
        d_z.sum(axis=0, out=g_hidden[k].bias)
        if k:
            d_h = d_z @ hidden[k].weight


def surrogate_gradients(
    params: PolicyParams,
    grads: PolicyParams,
    obs: np.ndarray,
    actions: np.ndarray,
    advantages: np.ndarray,
    old_log_prob: np.ndarray,
    returns: np.ndarray,
    clip_range: float,
    vf_coef: float,
    ent_coef: float,
    normalize_advantage: bool = True,
) -> tuple[float, float, float, float]:
    """Write d loss / d θ into ``grads``; return (policy loss, value loss, clip fraction, KL).

    The loss is SB3's PPO loss (module docstring); the KL is the k3 estimator
    mean((r - 1) - log r) SB3 logs as ``approx_kl``.
    """
    n = obs.shape[0]
    pi_acts = _hidden_forward(obs, params.pi_hidden)
    vf_acts = _hidden_forward(obs, params.vf_hidden)
    mu = pi_acts[-1] @ params.mu.weight.T + params.mu.bias
    values = (vf_acts[-1] @ params.value.weight.T + params.value.bias)[:, 0]
    inv_var = np.exp(-2.0 * params.log_std)
    diff = actions - mu
    sq = diff * diff * inv_var
    log_prob = (-0.5 * sq - params.log_std - LOG_SQRT_2PI).sum(axis=1)

    if normalize_advantage and n > 1:
        advantages = (advantages - advantages.mean()) / (advantages.std(ddof=1) + 1e-8)
    log_ratio = log_prob - old_log_prob
    ratio = np.exp(log_ratio)
    clipped = np.clip(ratio, 1.0 - clip_range, 1.0 + clip_range)
    surr1 = advantages * ratio
    surr2 = advantages * clipped
    policy_loss = -float(np.minimum(surr1, surr2).mean())
    value_err = values - returns
    value_loss = float((value_err * value_err).mean())

    # d loss / d ratio: min's gradient goes to the smaller branch, split on ties (torch);
    # the clipped branch passes it only inside [1 - eps, 1 + eps].
    share1 = np.where(surr1 < surr2, 1.0, np.where(surr1 == surr2, 0.5, 0.0)).astype(np.float32)
    inside = (ratio >= 1.0 - clip_range) & (ratio <= 1.0 + clip_range)
    d_ratio = -(advantages / n) * (share1 + (1.0 - share1) * inside)
    d_log_prob = (d_ratio * ratio)[:, None]
    d_mu = d_log_prob * diff * inv_var
    grads.log_std[...] = (d_log_prob * (sq - 1.0)).sum(axis=0)
    if ent_coef:
        grads.log_std[...] -= ent_coef
    _backward(d_mu, pi_acts, params.pi_hidden, params.mu, grads.pi_hidden, grads.mu)
    d_value = (vf_coef * 2.0 / n) * value_err[:, None]
    _backward(d_value, vf_acts, params.vf_hidden, params.value, grads.vf_hidden, grads.value)

    clip_fraction = float((np.abs(ratio - 1.0) > clip_range).mean())
    kl = float(((ratio - 1.0) - log_ratio).mean())
    return policy_loss, value_loss, clip_fraction, kl


def clip_grad_norm(grad: np.ndarray, max_norm: float) -> float:
    """Scale ``grad`` in place to global L2 norm <= ``max_norm`` (torch's ``clip_grad_norm_``)."""
    total = float(np.sqrt(np.dot(grad, grad)))
    coef = max_norm / (total + 1e-6)
    if coef < 1.0:
        grad *= np.float32(coef)
    return total


@dataclass
class AdamState:
    """Adam's first and second moments and step count for a flat parameter buffer."""

    exp_avg: np.ndarray
    exp_avg_sq: np.ndarray
    step: int = 0

    @classmethod
    def zeros_like(cls, flat: np.ndarray) -> AdamState:
        return cls(np.zeros_like(flat), np.zeros_like(flat))


def adam_step(
    param: np.ndarray,
    grad: np.ndarray,
    state: AdamState,
    lr: float,
    betas: tuple[float, float] = (0.9, 0.999),
    eps: float = 1e-8,
) -> None:
    """One Adam step in place (torch.optim.Adam without weight decay or amsgrad)."""
    beta1, beta2 = betas
    state.step += 1
    state.exp_avg += (1.0 - beta1) * (grad - state.exp_avg)
    state.exp_avg_sq *= beta2
    state.exp_avg_sq += (1.0 - beta2) * grad * grad
    bias1 = 1.0 - beta1**state.step
    bias2_sqrt = math.sqrt(1.0 - beta2**state.step)
    denom = np.sqrt(state.exp_avg_sq) / np.float32(bias2_sqrt) + np.float32(eps)
    param -= np.float32(lr / bias1) * state.exp_avg / denom
