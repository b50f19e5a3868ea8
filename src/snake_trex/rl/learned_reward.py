"""The reward an agent is trained on: R̂ of one or more PrefNets, combined (section 4.4).

The thesis trains each agent on one net's per-state output r̂(s). What the agent sees
beyond that is a set of choices the thesis leaves open (the mitigation study in
``docs/rl.md`` compares them on the same seeds):

* ``ensemble``: ``single`` (the thesis: one net per agent), ``mean`` of the approach's
  nets, or ``lower_bound`` = mean - k * std over the nets (pessimism where they disagree);
* ``bound``: clip r̂ to ``[low, high]``, the per-state range the training demonstrations
  span, so states outside that support cannot earn more than the best demonstrated one;
* ``ctrl_cost``: subtract ``c * |a|²`` as T-REX's MuJoCo set-up did;
* ``net_normalization``: ``none``, or ``running_std``, T-REX's MuJoCo wrapper
  (``VecTFPreferenceRewardNormalized`` in its code): each net's r̂ is divided by a
  running std of *that net's own r̂* (updated with every batch the agent sees, before it
  is used), clipped to ``+-net_clip`` (10 there), and only then combined. This is not
  SB3's ``VecNormalize`` reward normalisation (a running std of the discounted return,
  ``policy.normalize_reward``), which T-REX's agents had on top of it as well. T-REX's
  code returns the last net's normalised r̂ instead of the mean it sums (a slip in the
  line ``rews = r_hat / len(self.models)``); we combine as ``ensemble`` says.

* ``inputs`` (issue 28, ``reward_net.inputs``): what the nets read of a step ``(s, a, s')``
  (:mod:`snake_trex.preference.reward_inputs`): the reached observation s' (the thesis),
  s' with the action, or the transition (s, s'). Every net of one reward reads the same
  inputs (the layout they were trained on, saved with them); :meth:`LearnedReward.inputs_of`
  builds them from a batch of steps as training built them from the demonstrations.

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
from stable_baselines3.common.running_mean_std import RunningMeanStd

from snake_trex.preference.reward_inputs import InputLayout, assemble

Ensemble = Literal["single", "mean", "lower_bound"]
Inference = Literal["torch", "numpy"]
NetNormalization = Literal["none", "running_std"]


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
    """T-REX's MuJoCo control cost ``c * Σ_j a_j²`` per row of ``actions`` (n, action size)."""
    return coefficient * np.square(np.asarray(actions, dtype=np.float64)).sum(axis=-1)


def normalize_by_running_std(
    outputs: np.ndarray, stats: Sequence[RunningMeanStd], clip: float, epsilon: float = 1e-8
) -> np.ndarray:
    """T-REX's per-net normalisation: update each net's running variance (SB3's
    ``RunningMeanStd(shape=())``, OpenAI baselines' as T-REX used it) with its row of
    ``outputs`` (k, n), then divide the row by the running std and clip to ``+-clip``."""
    outputs = np.asarray(outputs, dtype=np.float64)
    if outputs.ndim != 2 or outputs.shape[0] != len(stats):
        raise ValueError(f"outputs: expected shape ({len(stats)}, n), got {outputs.shape}")
    if not clip > 0:
        raise ValueError(f"clip: must be positive, got {clip}")
    result = np.empty_like(outputs)
    if outputs.shape[1] == 0:
        return result
    for i, rms in enumerate(stats):
        rms.update(outputs[i])
        result[i] = np.clip(outputs[i] / np.sqrt(rms.var + epsilon), -clip, clip)
    return result


@torch.no_grad()
def net_outputs(nets: Sequence[torch.nn.Module], states: np.ndarray) -> np.ndarray:
    """r̂ of every net for a batch of inputs (n, F): (k, n) float64, one forward pass per net."""
    x = torch.from_numpy(np.ascontiguousarray(states, dtype=np.float32))
    return np.stack([net(x).reshape(len(states)).double().numpy() for net in nets])


@dataclass(frozen=True)
class NumpyPrefNet:
    """A PrefNet's r̂ (section 4.3: 27 -> 256 -> ReLU -> 256 -> ReLU -> 1) in numpy float32,
    with the net's z-score and input mask (issue 20 (g)), None where it has none."""

    weights: tuple[np.ndarray, ...]
    biases: tuple[np.ndarray, ...]
    input_mean: np.ndarray | None
    input_std: np.ndarray | None
    input_mask: np.ndarray | None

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
            masks = bool(getattr(net, "masks_inputs", False))
            mask = net.input_mask.numpy().copy() if masks else None
        return cls(weights, biases, mean, std, mask)

    def __call__(self, states: np.ndarray) -> np.ndarray:
        """r̂ of a batch of inputs (n, F) -> (n,) float32."""
        x = np.ascontiguousarray(states, dtype=np.float32)
        if x.ndim != 2 or x.shape[1] != self.weights[0].shape[0]:
            raise ValueError(f"expected inputs (n, {self.weights[0].shape[0]}), got {x.shape}")
        if self.input_mean is not None:
            x = (x - self.input_mean) / self.input_std
        if self.input_mask is not None:
            x = x * self.input_mask
        for w, b in zip(self.weights[:-1], self.biases[:-1], strict=True):
            x = np.maximum(x @ w + b, 0.0)
        return (x @ self.weights[-1] + self.biases[-1])[:, 0]


def _layout(net: torch.nn.Module) -> InputLayout:
    """A net's input layout: a PrefNet's own, else the observations of its input size."""
    layout = getattr(net, "layout", None)
    if isinstance(layout, InputLayout):
        return layout
    first = next((m for m in net.modules() if isinstance(m, torch.nn.Linear)), None)
    if first is None:
        raise ValueError("nets: a reward net must be a PrefNet (or start with a Linear layer)")
    return InputLayout("observation", int(first.in_features))


@dataclass(frozen=True)
class LearnedReward:
    """R̂ as the agent sees it: ``reward(states, actions, previous_states) -> (n,)``."""

    nets: tuple[torch.nn.Module, ...]
    ensemble: Ensemble = "single"
    std_weight: float = 1.0
    bound: tuple[float, float] | None = None
    ctrl_cost: float = 0.0
    inference: Inference = "torch"
    net_normalization: NetNormalization = "none"
    net_clip: float = 10.0

    def __post_init__(self) -> None:
        if not self.nets:
            raise ValueError("nets: need at least one reward net")
        if self.inference not in ("torch", "numpy"):
            raise ValueError(f"inference: expected 'torch' or 'numpy', got {self.inference!r}")
        if self.net_normalization not in ("none", "running_std"):
            raise ValueError(f"net_normalization: unknown {self.net_normalization!r}")
        if self.net_normalization != "none" and self.bound is not None:
            raise ValueError("net_normalization: a bound in r̂'s units cannot be combined with it")
        layouts = {_layout(net) for net in self.nets}
        if len(layouts) != 1:
            kinds = ", ".join(sorted(layout.describe() for layout in layouts))
            raise ValueError(f"nets: one reward's nets must read the same inputs, got {kinds}")
        object.__setattr__(self, "_input_layout", layouts.pop())
        stats = tuple(RunningMeanStd(shape=()) for _ in self.nets)
        object.__setattr__(self, "_stats", stats)
        object.__setattr__(self, "_numpy_nets", ())
        self.refresh()

    def refresh(self) -> None:
        """Take up the nets' current weights after they were changed in place (the
        relabelling rounds, :mod:`snake_trex.rl.relabel`): the nets go back to eval mode
        without gradients and the numpy inference copies are rebuilt; the running
        statistics of ``net_normalization`` go on."""
        for net in self.nets:
            net.eval()
            for p in net.parameters():
                p.requires_grad_(False)
        if self.inference == "numpy":
            numpy_nets = tuple(NumpyPrefNet.from_torch(n) for n in self.nets)
            object.__setattr__(self, "_numpy_nets", numpy_nets)

    @property
    def layout(self) -> InputLayout:
        """What the nets read of a step (``reward_net.inputs``)."""
        return self._input_layout  # type: ignore[attr-defined]

    @property
    def inputs(self) -> str:
        """The nets' ``reward_net.inputs`` kind."""
        return self.layout.inputs

    def inputs_of(
        self,
        states: np.ndarray,
        actions: np.ndarray | None = None,
        previous_states: np.ndarray | None = None,
    ) -> np.ndarray:
        """The nets' inputs (n, F) of a batch of steps: reached observations ``states``
        (n, D), their ``actions`` (n, A) and the observations ``previous_states`` (n, D)
        they began from (:func:`~snake_trex.preference.reward_inputs.assemble`;
        ValueError when the nets need what is not given)."""
        return assemble(self.layout, states, actions, previous_states)

    def net_outputs(self, states: np.ndarray) -> np.ndarray:
        """r̂ of every net for a batch of inputs (n, F): (k, n) float64."""
        if self.inference == "numpy":
            return np.stack([f(states).astype(np.float64) for f in self._numpy_nets])  # type: ignore[attr-defined]
        return net_outputs(self.nets, states)

    def state_reward(self, states: np.ndarray) -> np.ndarray:
        """Combined (and bounded) r̂ of a batch of inputs (n, F), without the control cost."""
        r = combine_ensemble(self.net_outputs(states), self.ensemble, self.std_weight)
        if self.bound is not None:
            r = bound_reward(r, *self.bound)
        return r

    def __call__(
        self,
        states: np.ndarray,
        actions: np.ndarray | None,
        previous_states: np.ndarray | None = None,
    ) -> np.ndarray:
        """The agent's reward of a batch of steps: observations ``states`` (n, D) reached
        by ``actions`` (n, A) from ``previous_states`` (n, D); (n,) float32. The nets read
        what their ``inputs`` say (:meth:`inputs_of`).

        With ``net_normalization="running_std"`` every call updates the nets' running
        statistics (the agent's stream of states, as in T-REX's wrapper).
        """
        x = self.inputs_of(states, actions, previous_states)
        if self.net_normalization == "running_std":
            outputs = normalize_by_running_std(
                self.net_outputs(x),
                self._stats,  # type: ignore[attr-defined]
                self.net_clip,
            )
            r = combine_ensemble(outputs, self.ensemble, self.std_weight)
        else:
            r = self.state_reward(x)
        if self.ctrl_cost and actions is not None:
            r = r - control_cost(actions, self.ctrl_cost)
        return r.astype(np.float32)

    def describe(self) -> dict[str, Any]:
        """The reward's settings, for ``agent.json``."""
        return {
            "n_nets": len(self.nets),
            "inputs": self.inputs,
            "ensemble": self.ensemble,
            "std_weight": self.std_weight,
            "bound": list(self.bound) if self.bound is not None else None,
            "ctrl_cost": self.ctrl_cost,
            "inference": self.inference,
            "net_normalization": self.net_normalization,
            "net_clip": self.net_clip,
        }


def support_bound(reward: LearnedReward, inputs: Sequence[np.ndarray]) -> LearnedReward:
    """``reward`` bounded to the range of its per-step r̂ over ``inputs`` (the
    demonstrations' steps as the nets read them, (..., F) arrays)."""
    values = [reward.state_reward(np.asarray(s).reshape(-1, np.shape(s)[-1])) for s in inputs]
    flat = np.concatenate(values) if values else np.empty(0)
    if flat.size == 0:
        raise ValueError("states: need at least one demonstration state for the bound")
    return replace(reward, bound=(float(flat.min()), float(flat.max())))
