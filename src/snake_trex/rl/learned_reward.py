"""The reward an agent is trained on: R̂ of one or more PrefNets, combined (section 4.4).

The thesis trains each agent on one net's per-state output r̂(s). What the agent sees
beyond that is a set of choices the thesis leaves open (the mitigation study in
``docs/rl.md`` compares them on the same seeds):

* ``ensemble``: ``single`` (the thesis: one net per agent), ``mean`` of the approach's
  nets, or ``lower_bound`` = mean - k * std over the nets (pessimism where they disagree);
* ``bound``: clip r̂ to ``[low, high]``, the per-state range the training demonstrations
  span, so states outside that support cannot earn more than the best demonstrated one;
* ``ctrl_cost``: subtract ``c * |a|²`` as T-REX's MuJoCo set-up did.

The maths is in pure functions over arrays; :class:`LearnedReward` ties them to nets.
With ``inference="numpy"`` (``policy.inference`` in ``params.yaml``) the nets' forward
pass runs as :class:`NumpyPrefNet`, the same function in numpy float32 without torch's
per-call overhead (equal to torch's output to float32 rounding, tested).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
import torch

Ensemble = Literal["single", "mean", "lower_bound"]
Inference = Literal["torch", "numpy"]


def combine_ensemble(outputs: np.ndarray, how: Ensemble, std_weight: float) -> np.ndarray:
    """Combine per-net rewards ``outputs`` (k, n) into (n,): one net, mean or mean - w*std."""
    outputs = np.asarray(outputs, dtype=np.float64)
    if outputs.ndim != 2 or outputs.shape[0] == 0:
        raise ValueError(f"outputs: expected shape (k >= 1, n), got {outputs.shape}")
    if how == "single":
        if outputs.shape[0] != 1:
            raise ValueError(f"ensemble 'single' needs one net, got {outputs.shape[0]}")
        return outputs[0]
    mean = outputs.mean(axis=0)
    if how == "mean":
        return mean
    if how == "lower_bound":
        return mean - std_weight * outputs.std(axis=0)
    raise ValueError(f"ensemble: unknown combination {how!r}")


def bound_reward(reward: np.ndarray, low: float, high: float) -> np.ndarray:
    """r̂ clipped to the demonstrations' per-state range ``[low, high]``."""
    if not low <= high:
        raise ValueError(f"bound: low {low} > high {high}")
    return np.clip(reward, low, high)


def control_cost(actions: np.ndarray, coefficient: float) -> np.ndarray:
    """T-REX's MuJoCo control cost ``c * Σ_j a_j²`` per row of ``actions`` (n, 8)."""
    return coefficient * np.square(np.asarray(actions, dtype=np.float64)).sum(axis=-1)


@torch.no_grad()
def net_outputs(nets: Sequence[torch.nn.Module], states: np.ndarray) -> np.ndarray:
    """r̂ of every net for a batch of states: (k, n) float64, one forward pass per net."""
    x = torch.from_numpy(np.ascontiguousarray(states, dtype=np.float32))
    return np.stack([net(x).reshape(len(states)).double().numpy() for net in nets])


@dataclass(frozen=True)
class NumpyPrefNet:
    """A PrefNet's r̂ (section 4.3: 27 -> 256 -> ReLU -> 256 -> ReLU -> 1) in numpy float32."""

    weights: tuple[np.ndarray, ...]
    biases: tuple[np.ndarray, ...]
    input_mean: np.ndarray | None
    input_std: np.ndarray | None

    @classmethod
    def from_torch(cls, net: torch.nn.Module) -> NumpyPrefNet:
        """The parameters of ``net`` (a :class:`~snake_trex.preference.prefnet.PrefNet`)."""
        layers = list(getattr(net, "layers", ()))
        kinds = [type(m) for m in layers]
        if kinds != [torch.nn.Linear, torch.nn.ReLU] * (len(layers) // 2) + [torch.nn.Linear]:
            raise ValueError("inference 'numpy': the reward net must be a PrefNet (ReLU MLP)")
        with torch.no_grad():
            linear = layers[::2]
            weights = tuple(m.weight.numpy().T.copy() for m in linear)
            biases = tuple(m.bias.numpy().copy() for m in linear)
            normalizes = bool(getattr(net, "normalizes_inputs", False))
            mean = net.input_mean.numpy().copy() if normalizes else None
            std = net.input_std.numpy().copy() if normalizes else None
        return cls(weights, biases, mean, std)

    def __call__(self, states: np.ndarray) -> np.ndarray:
        """r̂ of a batch of states (n, 27) -> (n,) float32."""
        x = np.ascontiguousarray(states, dtype=np.float32)
        if self.input_mean is not None:
            x = (x - self.input_mean) / self.input_std
        for w, b in zip(self.weights[:-1], self.biases[:-1], strict=True):
            x = np.maximum(x @ w + b, 0.0)
        return (x @ self.weights[-1] + self.biases[-1])[:, 0]


@dataclass(frozen=True)
class LearnedReward:
    """R̂ as the agent sees it: ``reward(states, actions) -> (n,)``."""

    nets: tuple[torch.nn.Module, ...]
    ensemble: Ensemble = "single"
    std_weight: float = 1.0
    bound: tuple[float, float] | None = None
    ctrl_cost: float = 0.0
    inference: Inference = "torch"

    def __post_init__(self) -> None:
        if not self.nets:
            raise ValueError("nets: need at least one reward net")
        if self.inference not in ("torch", "numpy"):
            raise ValueError(f"inference: expected 'torch' or 'numpy', got {self.inference!r}")
        for net in self.nets:
            net.eval()
            for p in net.parameters():
                p.requires_grad_(False)
        numpy_nets = ()
        if self.inference == "numpy":
            numpy_nets = tuple(NumpyPrefNet.from_torch(n) for n in self.nets)
        object.__setattr__(self, "_numpy_nets", numpy_nets)

    def net_outputs(self, states: np.ndarray) -> np.ndarray:
        """r̂ of every net for a batch of states: (k, n) float64."""
        if self.inference == "numpy":
            return np.stack([f(states).astype(np.float64) for f in self._numpy_nets])  # type: ignore[attr-defined]
        return net_outputs(self.nets, states)

    def state_reward(self, states: np.ndarray) -> np.ndarray:
        """Combined (and bounded) r̂ of the states, without the control cost."""
        r = combine_ensemble(self.net_outputs(states), self.ensemble, self.std_weight)
        if self.bound is not None:
            r = bound_reward(r, *self.bound)
        return r

    def __call__(self, states: np.ndarray, actions: np.ndarray | None) -> np.ndarray:
        r = self.state_reward(states)
        if self.ctrl_cost and actions is not None:
            r = r - control_cost(actions, self.ctrl_cost)
        return r.astype(np.float32)

    def describe(self) -> dict[str, Any]:
        """The reward's settings, for ``agent.json``."""
        return {
            "n_nets": len(self.nets),
            "ensemble": self.ensemble,
            "std_weight": self.std_weight,
            "bound": list(self.bound) if self.bound is not None else None,
            "ctrl_cost": self.ctrl_cost,
            "inference": self.inference,
        }


def support_bound(reward: LearnedReward, states: Sequence[np.ndarray]) -> LearnedReward:
    """``reward`` bounded to the range of its per-state r̂ over ``states`` (the demonstrations)."""
    values = [reward.state_reward(np.asarray(s).reshape(-1, np.shape(s)[-1])) for s in states]
    flat = np.concatenate(values) if values else np.empty(0)
    if flat.size == 0:
        raise ValueError("states: need at least one demonstration state for the bound")
    return replace(reward, bound=(float(flat.min()), float(flat.max())))
