"""PPO's update in numpy (snake_trex.rl.ppo_maths) against autograd and torch's Adam."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from torch.nn import functional as F

from snake_trex.rl import ppo_maths


def _torch_net(rng, hidden, obs_dim, act_dim, dtype=torch.float32):  # type: ignore[no-untyped-def]
    def mlp() -> list[torch.nn.Linear]:
        sizes = (obs_dim, *hidden)
        return [torch.nn.Linear(a, b, dtype=dtype) for a, b in itertools.pairwise(sizes)]

    pi, vf = mlp(), mlp()
    mu = torch.nn.Linear(hidden[-1], act_dim, dtype=dtype)
    value = torch.nn.Linear(hidden[-1], 1, dtype=dtype)
    log_std = torch.nn.Parameter(torch.tensor(rng.uniform(-1.5, 0.5, act_dim), dtype=dtype))
    with torch.no_grad():
        for layer in (*pi, *vf, mu, value):
            layer.weight.copy_(torch.tensor(rng.normal(0, 0.4, layer.weight.shape)))
            layer.bias.copy_(torch.tensor(rng.normal(0, 0.1, layer.bias.shape)))
    return pi, vf, mu, value, log_std


def _views(pi, vf, mu, value, log_std, grad: bool, dtype=np.float32) -> ppo_maths.PolicyParams:  # type: ignore[no-untyped-def]
    tensors = [t for layer in (*pi, *vf, mu, value) for t in (layer.weight, layer.bias)]
    tensors.append(log_std)
    sizes = [t.numel() for t in tensors]
    flat = np.zeros(sum(sizes), dtype=dtype)
    out, offset = [], 0
    for t, size in zip(tensors, sizes, strict=True):
        view = flat[offset : offset + size].reshape(tuple(t.shape))
        if not grad:
            view[...] = t.detach().numpy()
        out.append(view)
        offset += size
    layers = [ppo_maths.Layer(out[i], out[i + 1]) for i in range(0, len(out) - 1, 2)]
    k = len(pi)
    return ppo_maths.PolicyParams(
        flat=flat,
        pi_hidden=tuple(layers[:k]),
        vf_hidden=tuple(layers[k : 2 * k]),
        mu=layers[2 * k],
        value=layers[2 * k + 1],
        log_std=out[-1],
    )


@settings(max_examples=25, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.sampled_from([2, 7, 64]),
    hidden=st.sampled_from([(16,), (64, 64), (8, 12, 6)]),
    clip_range=st.floats(0.01, 0.5),
    ent_coef=st.sampled_from([0.0, 0.01]),
    spread=st.floats(0.0, 1.0),
)
def test_surrogate_gradients_equal_autograd(
    seed: int,
    n: int,
    hidden: tuple[int, ...],
    clip_range: float,
    ent_coef: float,
    spread: float,
) -> None:
    """d loss / d θ of the numpy maths = autograd on SB3's loss (both in float64)."""
    got, want = _gradients_both_ways(seed, n, hidden, clip_range, ent_coef, spread, np.float64)
    assert got.dtype == np.float64
    np.testing.assert_allclose(got, want, rtol=1e-7, atol=1e-10 * np.abs(want).max())


def test_surrogate_gradients_in_float32() -> None:
    """The pipeline's float32: the dtype is kept and the gradients agree to its rounding."""
    got, want = _gradients_both_ways(7, 64, (64, 64), 0.2, 0.0, 0.1, np.float32)
    assert got.dtype == np.float32
    np.testing.assert_allclose(got, want, rtol=1e-3, atol=1e-4 * np.abs(want).max())


def _gradients_both_ways(  # type: ignore[no-untyped-def]
    seed: int,
    n: int,
    hidden: tuple[int, ...],
    clip_range: float,
    ent_coef: float,
    spread: float,
    dtype,
):
    """(numpy, autograd) gradients of SB3's PPO loss for random inputs; losses checked."""
    rng = np.random.default_rng(seed)
    obs_dim, act_dim = 5, 3
    tdtype = torch.float64 if dtype == np.float64 else torch.float32
    pi, vf, mu, value, log_std = _torch_net(rng, hidden, obs_dim, act_dim, tdtype)
    obs = rng.normal(size=(n, obs_dim)).astype(dtype)
    actions = rng.normal(size=(n, act_dim)).astype(dtype)
    advantages = rng.normal(size=n).astype(dtype)
    returns = rng.normal(size=n).astype(dtype)

    def forward(x: torch.Tensor):  # type: ignore[no-untyped-def]
        h, g = x, x
        for layer in pi:
            h = torch.tanh(layer(h))
        for layer in vf:
            g = torch.tanh(layer(g))
        return mu(h), value(g).flatten()

    x = torch.from_numpy(obs)
    with torch.no_grad():
        mean0, _ = forward(x)
        dist0 = torch.distributions.Normal(mean0, torch.ones_like(mean0) * log_std.exp())
        # old log-probabilities near the new ones, so that some ratios are clipped
        old = dist0.log_prob(torch.from_numpy(actions)).sum(1) + torch.from_numpy(
            rng.normal(0, spread, n).astype(dtype)
        )
    mean, values = forward(x)
    dist = torch.distributions.Normal(mean, torch.ones_like(mean) * log_std.exp())
    log_prob = dist.log_prob(torch.from_numpy(actions)).sum(1)
    adv = torch.from_numpy(advantages)
    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
    ratio = torch.exp(log_prob - old)
    policy_loss = -torch.min(
        adv * ratio, adv * torch.clamp(ratio, 1 - clip_range, 1 + clip_range)
    ).mean()
    value_loss = F.mse_loss(torch.from_numpy(returns), values)
    loss = policy_loss + ent_coef * -dist.entropy().sum(1).mean() + 0.5 * value_loss
    loss.backward()

    theta = _views(pi, vf, mu, value, log_std, grad=False, dtype=dtype)
    grads = _views(pi, vf, mu, value, log_std, grad=True, dtype=dtype)
    got = ppo_maths.surrogate_gradients(
        theta, grads, obs, actions, advantages, old.numpy(), returns, clip_range, 0.5, ent_coef
    )
    scale = 1e-4 if dtype == np.float32 else 1e-9
    assert got[0] == pytest.approx(policy_loss.item(), rel=scale, abs=scale)
    assert got[1] == pytest.approx(value_loss.item(), rel=scale, abs=scale)
    expected = [p.grad for layer in (*pi, *vf, mu, value) for p in (layer.weight, layer.bias)]
    expected.append(log_std.grad)
    want = torch.cat([g.flatten() for g in expected]).numpy()
    return grads.flat, want


@settings(max_examples=20, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), max_norm=st.floats(0.01, 10.0), steps=st.integers(1, 5))
def test_clip_and_adam_equal_torch(seed: int, max_norm: float, steps: int) -> None:
    """Gradient-norm clipping and Adam steps equal torch's to float32 rounding."""
    rng = np.random.default_rng(seed)
    start = rng.normal(size=40).astype(np.float32)
    param = torch.nn.Parameter(torch.from_numpy(start.copy()))
    optimizer = torch.optim.Adam([param], lr=0.05, eps=1e-8)
    mine = start.copy()
    state = ppo_maths.AdamState.zeros_like(mine)
    for _ in range(steps):
        g = rng.normal(0, 3, 40).astype(np.float32)
        param.grad = torch.from_numpy(g.copy())
        torch.nn.utils.clip_grad_norm_([param], max_norm)
        optimizer.step()
        total = ppo_maths.clip_grad_norm(g, max_norm)
        assert total == pytest.approx(
            float(np.linalg.norm(g / min(1, max_norm / (total + 1e-6)))), rel=1e-5
        )
        ppo_maths.adam_step(mine, g, state, lr=0.05)
        assert mine.dtype == np.float32
    np.testing.assert_allclose(mine, param.detach().numpy(), rtol=1e-5, atol=1e-6)
    moments = optimizer.state[param]
    np.testing.assert_allclose(state.exp_avg, moments["exp_avg"].numpy(), rtol=1e-5, atol=1e-7)
    np.testing.assert_allclose(state.exp_avg_sq, moments["exp_avg_sq"].numpy(), rtol=1e-5)
    assert state.step == steps
