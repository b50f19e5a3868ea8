"""PPO's update and roll-out forward pass (tables A.1/A.2), without SB3's overhead.

SB3's ``PPO.train`` spends most of its time outside the arithmetic of the update: every
minibatch copies six numpy slices into new tensors, builds a ``torch.distributions.Normal``
(with its argument checks), computes the entropy even when its coefficient is 0, turns
five logging statistics into Python floats, and dispatches some hundred small torch
operations for a 64-sample batch. :class:`LeanPPO` is SB3's PPO (roll-outs, GAE, buffer,
schedules, saving) with :meth:`~LeanPPO.train` replaced by one of two updates, chosen by
the ``update`` parameter of ``params.yaml`` (docs/pipeline.md "Where the time goes"):

``torch`` - the same operations in the same order as SB3, byte-identical parameters:

* the rollout buffer is flattened and turned into tensors once per update, and each
  minibatch is an index into them, drawn from the same ``np.random.permutation`` per
  epoch as ``RolloutBuffer.get``;
* the Gaussian log-likelihood is torch's ``Normal.log_prob`` written out (same
  expression, same order), on SB3's ``ones_like(mean) * exp(log_std)`` standard deviation;
* the entropy term is left out of the graph when ``ent_coef`` is 0 (A.1/A.2): it adds
  exactly 0 to the loss and to every gradient;
* the logging statistics are summed as tensors and read once per update.

``numpy`` - the same algorithm in :mod:`snake_trex.rl.ppo_maths` (gradients by hand, one
flat parameter buffer, Adam on it): same minibatches, same losses and schedules, equal
to SB3 to float32 rounding but not bit for bit, so results differ from ``torch`` by
that rounding, amplified by training. The torch policy's parameters (used by the
roll-out and saved with the model) are views of the flat buffer, and Adam's moments are
kept in the torch optimizer's state, so a saved model is complete either way.

The roll-out's forward pass (``inference`` in ``params.yaml``): SB3 runs the policy as a
torch module for every vectorised step (some 30 module calls and a
``torch.distributions.Normal`` for a batch of 8 observations, 0.26 ms). With ``numpy``,
:meth:`LeanPPO.collect_rollouts` runs SB3's own roll-out loop but answers its policy
calls (``forward``, ``predict_values``) with :func:`~snake_trex.rl.ppo_maths.mean_action`,
:func:`~snake_trex.rl.ppo_maths.state_value` and
:func:`~snake_trex.rl.ppo_maths.gaussian_log_prob` on views of the torch parameters
(0.03 ms). The Gaussian noise is drawn from torch's global generator in the same shape
and order as SB3's ``Normal.rsample``, so actions differ from ``torch`` inference only by
the float32 rounding of μ(s). Evaluation and demonstrations use
:class:`~snake_trex.rl.actor.NumpyGaussianActor` either way.

Features SB3 offers beyond A.1/A.2 (value-function clipping, ``target_kl``, non-Box action
spaces, separate feature extractors, activations other than tanh for ``numpy``) are
refused at construction rather than silently ignored.
"""

from __future__ import annotations

import functools
import math
from typing import Any, Literal

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3 import PPO
from stable_baselines3.common.utils import explained_variance
from torch.nn import functional as F

from snake_trex.rl import ppo_maths
from snake_trex.rl.ppo_maths import LOG_SQRT_2PI

__all__ = ["LeanPPO"]

_BUFFER_FIELDS = ("observations", "actions", "values", "log_probs", "advantages", "returns")


class LeanPPO(PPO):
    """SB3's PPO with :meth:`train` (``update``) and the roll-out's forward pass
    (``inference``) rewritten for speed, each in torch or numpy."""

    def __init__(
        self,
        *args: Any,
        update: Literal["torch", "numpy"] = "torch",
        inference: Literal["torch", "numpy"] = "torch",
        **kwargs: Any,
    ):
        for name, value in (("update", update), ("inference", inference)):
            if value not in ("torch", "numpy"):
                raise ValueError(f"{name}: expected 'torch' or 'numpy', got {value!r}")
        self.update = update
        self.inference = inference
        self._flat: tuple[ppo_maths.PolicyParams, ppo_maths.PolicyParams, Any] | None = None
        super().__init__(*args, **kwargs)
        if not isinstance(self.action_space, spaces.Box):
            raise ValueError("LeanPPO: only Box action spaces (the snake's servo set-points)")
        if self.clip_range_vf is not None or self.target_kl is not None:
            raise ValueError("LeanPPO: clip_range_vf and target_kl are not part of A.1/A.2")
        if not self.policy.share_features_extractor:
            raise ValueError("LeanPPO: the policy must share its (flatten) feature extractor")

    def collect_rollouts(
        self, env: Any, callback: Any, rollout_buffer: Any, n_rollout_steps: int
    ) -> bool:
        """SB3's roll-out loop; with ``inference='numpy'`` its policy calls run in numpy."""
        if self.inference == "torch":
            return super().collect_rollouts(env, callback, rollout_buffer, n_rollout_steps)
        policy = self.policy
        # Views of the parameters' current storage (the numpy update may have moved them).
        named = {name: p.detach().numpy() for name, p in policy.named_parameters()}
        params = _policy_params(policy, named, np.empty(0, dtype=np.float32), "inference")
        policy.forward = functools.partial(_numpy_forward, params)  # instance attributes
        policy.predict_values = functools.partial(_numpy_values, params)  # shadow the methods
        try:
            return super().collect_rollouts(env, callback, rollout_buffer, n_rollout_steps)
        finally:
            del policy.forward, policy.predict_values

    def _excluded_save_params(self) -> list[str]:
        """The flat buffers are views of the policy (saved with it), not model data."""
        return [*super()._excluded_save_params(), "_flat"]

    def _flatten_buffer(self) -> Any:
        """The rollout buffer, flattened in place as ``RolloutBuffer.get`` does (once)."""
        buf = self.rollout_buffer
        if not buf.generator_ready:
            for name in _BUFFER_FIELDS:
                buf.__dict__[name] = buf.swap_and_flatten(buf.__dict__[name])
            buf.generator_ready = True
        return buf

    def _minibatch_tensors(self) -> dict[str, torch.Tensor]:
        """The rollout buffer flattened as ``RolloutBuffer.get`` does, as tensors, once."""
        buf = self._flatten_buffer()
        out = {name: torch.tensor(buf.__dict__[name]) for name in _BUFFER_FIELDS}
        out["actions"] = out["actions"].float()
        for name in ("values", "log_probs", "advantages", "returns"):
            out[name] = out[name].flatten()
        return out

    def train(self) -> None:
        """One PPO update on the collected roll-out (SB3 ``PPO.train``)."""
        if self.update == "numpy":
            self._train_numpy()
        else:
            self._train_torch()

    def _train_torch(self) -> None:
        """SB3's arithmetic, operation for operation: byte-identical parameters."""
        policy = self.policy
        policy.set_training_mode(True)
        self._update_learning_rate(policy.optimizer)
        clip_range = self.clip_range(self._current_progress_remaining)  # type: ignore[operator]
        data = self._minibatch_tensors()
        n = self.rollout_buffer.buffer_size * self.rollout_buffer.n_envs
        batch = self.batch_size
        pi_net = policy.mlp_extractor.policy_net
        vf_net = policy.mlp_extractor.value_net
        params = list(policy.parameters())
        stats = torch.zeros(5)  # policy loss, value loss, entropy loss, clip fraction, kl
        n_minibatches = 0
        kl_last_epoch = torch.zeros(())
        for _ in range(self.n_epochs):
            indices = np.random.permutation(n)
            kl_epoch = torch.zeros(())
            n_epoch = 0
            for start in range(0, n, batch):
                idx = torch.from_numpy(indices[start : start + batch])
                obs = data["observations"][idx]
                actions = data["actions"][idx]
                advantages = data["advantages"][idx]
                old_log_prob = data["log_probs"][idx]
                returns = data["returns"][idx]

                features = policy.extract_features(obs)
                latent_pi = pi_net(features)
                mean = policy.action_net(latent_pi)
                std = torch.ones_like(mean) * policy.log_std.exp()
                log_prob = (-((actions - mean) ** 2) / (2 * std**2) - std.log() - LOG_SQRT_2PI).sum(
                    dim=1
                )
                values = policy.value_net(vf_net(features)).flatten()

                if self.normalize_advantage and len(advantages) > 1:
                    advantages = (advantages - advantages.mean()) / (advantages.std() + 1e-8)
                ratio = torch.exp(log_prob - old_log_prob)
                policy_loss_1 = advantages * ratio
                policy_loss_2 = advantages * torch.clamp(ratio, 1 - clip_range, 1 + clip_range)
                policy_loss = -torch.min(policy_loss_1, policy_loss_2).mean()
                value_loss = F.mse_loss(returns, values)
                if self.ent_coef != 0:
                    entropy = (0.5 + 0.5 * math.log(2 * math.pi) + torch.log(std)).sum(dim=1)
                    entropy_loss = -torch.mean(entropy)
                    loss = policy_loss + self.ent_coef * entropy_loss + self.vf_coef * value_loss
                else:
                    entropy_loss = None
                    loss = policy_loss + self.vf_coef * value_loss

                with torch.no_grad():
                    log_ratio = log_prob - old_log_prob
                    kl = torch.mean((torch.exp(log_ratio) - 1) - log_ratio)
                    clipped = torch.mean((torch.abs(ratio - 1) > clip_range).float())
                    stats += torch.stack(
                        (
                            policy_loss,
                            value_loss,
                            torch.zeros(()) if entropy_loss is None else entropy_loss,
                            clipped,
                            kl,
                        )
                    )
                    kl_epoch += kl
                n_minibatches += 1
                n_epoch += 1

                policy.optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(params, self.max_grad_norm)
                policy.optimizer.step()
            self._n_updates += 1
            kl_last_epoch = kl_epoch / n_epoch

        means = (stats / n_minibatches).tolist()
        rb = self.rollout_buffer
        self.logger.record("train/policy_gradient_loss", means[0])
        self.logger.record("train/value_loss", means[1])
        if self.ent_coef != 0:
            self.logger.record("train/entropy_loss", means[2])
        self.logger.record("train/clip_fraction", means[3])
        self.logger.record("train/approx_kl", float(kl_last_epoch))
        self.logger.record("train/loss", loss.item())
        self.logger.record(
            "train/explained_variance",
            explained_variance(rb.values.flatten(), rb.returns.flatten()),
        )
        self.logger.record("train/std", torch.exp(policy.log_std).mean().item())
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/clip_range", clip_range)

    # -- numpy update -----------------------------------------------------------------
    def _bind_flat(self) -> tuple[ppo_maths.PolicyParams, ppo_maths.PolicyParams, Any]:
        """Move the policy's parameters into one flat float32 buffer (torch keeps views)."""
        if self._flat is not None:
            return self._flat
        policy = self.policy
        named = dict(policy.named_parameters())
        sizes = {name: p.numel() for name, p in named.items()}
        flat = np.empty(sum(sizes.values()), dtype=np.float32)
        grad = np.zeros_like(flat)
        views: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        offset = 0
        for name, p in named.items():
            shape = tuple(p.shape)
            view = flat[offset : offset + sizes[name]].reshape(shape)
            view[...] = p.detach().numpy()
            views[name] = (view, grad[offset : offset + sizes[name]].reshape(shape))
            p.data = torch.from_numpy(view)
            offset += sizes[name]

        # Adam's moments: flat buffers whose slices are the torch optimizer's state.
        adam = ppo_maths.AdamState.zeros_like(flat)
        optimizer = policy.optimizer
        offset = 0
        for p in named.values():
            size = p.numel()
            old = optimizer.state.get(p)
            m = adam.exp_avg[offset : offset + size].reshape(tuple(p.shape))
            v = adam.exp_avg_sq[offset : offset + size].reshape(tuple(p.shape))
            if old:
                m[...] = old["exp_avg"].numpy()
                v[...] = old["exp_avg_sq"].numpy()
                adam.step = int(old["step"])
            optimizer.state[p] = {
                "step": torch.tensor(float(adam.step)),
                "exp_avg": torch.from_numpy(m),
                "exp_avg_sq": torch.from_numpy(v),
            }
            offset += size
        values = {name: view for name, (view, _) in views.items()}
        gradients = {name: g for name, (_, g) in views.items()}
        self._flat = (
            _policy_params(policy, values, flat, "update"),
            _policy_params(policy, gradients, grad, "update"),
            adam,
        )
        return self._flat

    def _train_numpy(self) -> None:
        """The same update in :mod:`snake_trex.rl.ppo_maths` (float32, not bit-identical)."""
        theta, grads, adam = self._bind_flat()
        policy = self.policy
        policy.set_training_mode(True)
        self._update_learning_rate(policy.optimizer)
        group = policy.optimizer.param_groups[0]
        if group.get("weight_decay", 0) or group.get("amsgrad", False):
            raise ValueError("update 'numpy': Adam without weight decay or amsgrad only")
        lr, betas, eps = float(group["lr"]), tuple(group["betas"]), float(group["eps"])
        clip_range = float(self.clip_range(self._current_progress_remaining))  # type: ignore[operator]
        buf = self._flatten_buffer()
        obs_all = buf.observations.astype(np.float32, copy=False)
        act_all = buf.actions.astype(np.float32, copy=False)
        adv_all = buf.advantages.reshape(-1).astype(np.float32)
        logp_all = buf.log_probs.reshape(-1).astype(np.float32)
        ret_all = buf.returns.reshape(-1).astype(np.float32)
        n = buf.buffer_size * buf.n_envs
        stats = np.zeros(4)
        n_minibatches = 0
        kl_epoch = 0.0  # the last epoch's mean KL, logged as approx_kl
        for _ in range(self.n_epochs):
            indices = np.random.permutation(n)
            kl_epoch, n_epoch = 0.0, 0
            for start in range(0, n, self.batch_size):
                idx = indices[start : start + self.batch_size]
                out = ppo_maths.surrogate_gradients(
                    theta,
                    grads,
                    obs_all[idx],
                    act_all[idx],
                    adv_all[idx],
                    logp_all[idx],
                    ret_all[idx],
                    clip_range,
                    self.vf_coef,
                    self.ent_coef,
                    self.normalize_advantage,
                )
                stats += out
                kl_epoch += out[3]
                n_minibatches += 1
                n_epoch += 1
                ppo_maths.clip_grad_norm(grads.flat, self.max_grad_norm)
                ppo_maths.adam_step(theta.flat, grads.flat, adam, lr, betas, eps)  # type: ignore[arg-type]
            self._n_updates += 1
            kl_epoch /= n_epoch
        for state in policy.optimizer.state.values():
            state["step"].fill_(float(adam.step))

        means = stats / n_minibatches
        self.logger.record("train/policy_gradient_loss", float(means[0]))
        self.logger.record("train/value_loss", float(means[1]))
        self.logger.record("train/clip_fraction", float(means[2]))
        self.logger.record("train/approx_kl", kl_epoch)
        self.logger.record(
            "train/explained_variance",
            explained_variance(buf.values.flatten(), buf.returns.flatten()),
        )
        self.logger.record("train/std", float(np.exp(theta.log_std).mean()))
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/clip_range", clip_range)


def _policy_params(
    policy: Any, views: dict[str, np.ndarray], flat: np.ndarray, what: str
) -> ppo_maths.PolicyParams:
    """The actor-critic's layers as :class:`~snake_trex.rl.ppo_maths.PolicyParams`.

    ``views`` maps the policy's parameter names to arrays of their shape (the values, or
    the gradients, as views of ``flat``).
    """

    def hidden(prefix: str, net: torch.nn.Sequential) -> tuple[ppo_maths.Layer, ...]:
        modules = list(net)
        if not all(
            isinstance(m, torch.nn.Linear if i % 2 == 0 else torch.nn.Tanh)
            for i, m in enumerate(modules)
        ):
            raise ValueError(f"{what} 'numpy': the policy must be a tanh MLP (A.1/A.2)")
        return tuple(
            ppo_maths.Layer(views[f"{prefix}.{i}.weight"], views[f"{prefix}.{i}.bias"])
            for i in range(0, len(modules), 2)
        )

    ext = policy.mlp_extractor
    return ppo_maths.PolicyParams(
        flat=flat,
        pi_hidden=hidden("mlp_extractor.policy_net", ext.policy_net),
        mu=ppo_maths.Layer(views["action_net.weight"], views["action_net.bias"]),
        vf_hidden=hidden("mlp_extractor.value_net", ext.value_net),
        value=ppo_maths.Layer(views["value_net.weight"], views["value_net.bias"]),
        log_std=views["log_std"],
    )


def _numpy_forward(
    params: ppo_maths.PolicyParams, obs: torch.Tensor, deterministic: bool = False
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """SB3's ``ActorCriticPolicy.forward`` (actions, values, log-probabilities) in numpy.

    The noise is ``torch.empty(shape).normal_()``, what ``Normal.rsample`` draws.
    """
    x = obs.numpy().astype(np.float32, copy=False)
    mu = ppo_maths.mean_action(params, x)
    if deterministic:
        actions = mu
    else:
        noise = torch.empty(mu.shape).normal_().numpy()
        actions = mu + noise * np.exp(params.log_std)
    log_prob = ppo_maths.gaussian_log_prob(actions, mu, params.log_std)
    values = ppo_maths.state_value(params, x)[:, None]
    return torch.from_numpy(actions), torch.from_numpy(values), torch.from_numpy(log_prob)


def _numpy_values(params: ppo_maths.PolicyParams, obs: torch.Tensor) -> torch.Tensor:
    """SB3's ``ActorCriticPolicy.predict_values`` in numpy: V(s) of shape (n, 1)."""
    x = obs.numpy().astype(np.float32, copy=False)
    return torch.from_numpy(ppo_maths.state_value(params, x)[:, None])
