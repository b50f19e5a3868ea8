"""PrefNet, the learnt reward function R̂ of section 4.3, and its persistence.

Architecture (section 4.3): 27 inputs -> 256 -> ReLU -> 256 -> ReLU -> 1, no output
activation.  ``forward`` maps every state to its predicted reward r̂; the predicted
return of a (sub-)trajectory is the sum of its per-state outputs, ĝ = Σ_t r̂(s_t)
(section 4.3 step 2, eq. 5.3a).

Input normalisation (a choice the thesis leaves open, ``reward_net.input_normalization``):
the observation mixes degrees (heading), N m (servo forces) and m/s (head velocity), so
a net may z-score its inputs with the mean and std of its training states. The
statistics are buffers of the net (``input_mean``, ``input_std``), saved with its
weights and applied inside ``forward`` / ``returns``, so every user of the net (ranking,
reward wrapper, probe) sees the same function. Without them the net takes raw states.

Input mask (beyond the thesis, issue 20 (g); ``reward_net.masked_inputs``): a buffer
``input_mask`` (1 = kept, 0 = masked) multiplies the inputs after the z-score in every
path (``forward``, ``returns``, and so :func:`predict_state_rewards` and the numpy twin
:class:`snake_trex.rl.learned_reward.NumpyPrefNet`), so r̂ cannot depend on a masked
input at all. :meth:`PrefNet.set_input_mask` also zeroes the first layer's weights of the
masked columns (training sets the mask before the first step and again on the weights it
keeps), so a saved net reads the same with or without its mask. A net saved before the
mask existed loads with all ones.

Inputs (beyond the thesis, issue 28; ``reward_net.inputs``): the net reads one step's
input vector of :class:`~snake_trex.preference.reward_inputs.InputLayout`, the thesis'
reached observation s' (27 values for the snake), s' with the step's action, or the
transition (s, s'). The layout is a buffer of the net (``input_layout``: the kind's code,
D and A, int64), saved with its weights; a net saved before it existed loads as
``observation``. :func:`load_prefnet` refuses a net of other inputs than the caller's,
and ``forward`` refuses inputs of another size (a transition net does not score single
states). The z-score, the mask and the first layer span the whole input vector.

Weights are stored as a plain ``state_dict`` with ``torch.save`` and read back with
``torch.load(..., weights_only=True)`` (no arbitrary unpickling).
"""

from __future__ import annotations

import os
import pickle
import zipfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch
from torch import nn

from snake_trex.io import atomic_write
from snake_trex.preference.reward_inputs import INPUT_CODES, InputLayout, trajectory_inputs
from snake_trex.preference.trajectories import OBS_DIM, Trajectory

HIDDEN_DIM = 256
"""Width of PrefNet's two hidden layers (section 4.3)."""


_NORMALIZATION_BUFFERS = ("input_mean", "input_std")
_MASK_BUFFER = "input_mask"
_LAYOUT_BUFFER = "input_layout"
_KINDS = {code: kind for kind, code in INPUT_CODES.items()}


class PrefNetFileError(ValueError):
    """A PrefNet weights file is missing, unreadable or does not fit the architecture."""


class PrefNet(nn.Module):
    """Per-step reward network R̂: (..., F) -> (...) (section 4.3), F the size of its
    inputs (:attr:`layout`; 27 for the thesis' snake observation)."""

    def __init__(
        self,
        obs_dim: int = OBS_DIM,
        hidden_dim: int = HIDDEN_DIM,
        inputs: str = "observation",
        action_dim: int = 0,
    ) -> None:
        super().__init__()
        self.layout = InputLayout(inputs, obs_dim, action_dim)
        self.obs_dim = obs_dim
        self.input_dim = self.layout.size
        self.hidden_dim = hidden_dim
        self.layers = nn.Sequential(
            nn.Linear(self.input_dim, hidden_dim),
            nn.ReLU(),
            nn.Linear(hidden_dim, hidden_dim),
            nn.ReLU(),
            nn.Linear(hidden_dim, 1),
        )
        self.register_buffer("input_mean", torch.zeros(self.input_dim))
        self.register_buffer("input_std", torch.ones(self.input_dim))
        self.register_buffer("input_mask", torch.ones(self.input_dim))
        layout = [INPUT_CODES[inputs], obs_dim, action_dim]
        self.register_buffer(_LAYOUT_BUFFER, torch.tensor(layout, dtype=torch.int64))

    @classmethod
    def for_layout(cls, layout: InputLayout, hidden_dim: int = HIDDEN_DIM) -> PrefNet:
        """A net reading inputs of ``layout``."""
        return cls(layout.obs_dim, hidden_dim, layout.inputs, layout.action_dim)

    @property
    def inputs(self) -> str:
        """What the net reads of a step (``reward_net.inputs``)."""
        return self.layout.inputs

    @property
    def normalizes_inputs(self) -> bool:
        """True when the net z-scores its inputs (statistics other than 0 / 1)."""
        return bool((self.input_mean != 0).any() or (self.input_std != 1).any())

    def set_input_normalization(self, states: np.ndarray | torch.Tensor) -> None:
        """Z-score inputs with the mean and std of ``states`` (..., F); std floored at 1e-6."""
        flat = torch.as_tensor(np.asarray(states, dtype=np.float64)).reshape(-1, self.input_dim)
        self.input_mean.copy_(flat.mean(dim=0).float())
        self.input_std.copy_(flat.std(dim=0, correction=0).clamp_min(1e-6).float())

    @property
    def masks_inputs(self) -> bool:
        """True when some inputs are masked (an ``input_mask`` entry is 0)."""
        return bool((self.input_mask == 0).any())

    @torch.no_grad()
    def set_input_mask(self, mask: Sequence[float] | np.ndarray | torch.Tensor) -> None:
        """Mask inputs (issue 20 (g)): ``mask`` (F,) holds 1 = kept, 0 = masked.

        Also zeroes the first layer's weights of the masked columns: they multiply a
        zero input, so r̂ is unchanged, and the saved weights then say the same.
        """
        values = torch.as_tensor(np.asarray(mask, dtype=np.float32))
        if values.shape != (self.input_dim,) or not bool(((values == 0) | (values == 1)).all()):
            raise ValueError(f"input mask: expected ({self.input_dim},) zeros and ones")
        self.input_mask.copy_(values)
        self.layers[0].weight.mul_(self.input_mask)

    def _inputs(self, flat: torch.Tensor) -> torch.Tensor:
        if self.normalizes_inputs:
            flat = (flat - self.input_mean) / self.input_std
        if self.masks_inputs:
            flat = flat * self.input_mask
        return flat

    def _wrong_size(self, shape: Sequence[int], what: str) -> ValueError:
        return ValueError(
            f"{self.layout.describe()}; expected {what} (..., {self.input_dim}), got {tuple(shape)}"
        )

    def forward(self, states: torch.Tensor) -> torch.Tensor:
        """Predicted reward r̂ of every step's inputs: (..., F) -> (...)."""
        if states.shape[-1] != self.input_dim:
            raise self._wrong_size(states.shape, "inputs")
        flat = self._inputs(states.reshape(-1, self.input_dim))
        return self.layers(flat).reshape(states.shape[:-1])

    def returns(self, states: torch.Tensor) -> torch.Tensor:
        """Predicted returns ĝ of (sub-)trajectories: (..., λ, F) -> (...).

        ĝ = Σ_t r̂(s_t) (section 4.3 step 2), the same function as
        ``self(states).sum(-1)`` (equal up to float rounding), computed faster:

        * the output layer is affine, so it is applied after summing the last hidden
          layer over time, ``Σ_t (w·h_t + b) = w·Σ_t h_t + λ b``;
        * when gradients are needed, a hand-written backward pass
          (:class:`_SubtrajectoryReturns`) reuses the saved activations in place
          instead of autograd's generic one -- about 20 % faster per training step on
          one CPU core, and checked against autograd in the tests.  Because of the
          in-place reuse the graph supports one backward pass; a second one (with
          ``retain_graph=True``) raises autograd's in-place modification error.
        """
        if states.ndim < 2 or states.shape[-1] != self.input_dim:
            raise self._wrong_size(states.shape, "inputs of sub-trajectories (λ,)")
        *batch, length, _ = states.shape
        flat = self._inputs(states.reshape(-1, self.input_dim))
        first, second, out = self.layers[0], self.layers[2], self.layers[4]
        params = (first.weight, first.bias, second.weight, second.bias, out.weight, out.bias)
        if torch.is_grad_enabled() and (flat.requires_grad or any(p.requires_grad for p in params)):
            g = _SubtrajectoryReturns.apply(flat, *params, length)
        else:
            hidden = self.layers[:4](flat)
            summed = hidden.reshape(-1, length, self.hidden_dim).sum(dim=1)
            g = summed @ out.weight[0] + length * out.bias[0]
        return g.reshape(batch)


class _SubtrajectoryReturns(torch.autograd.Function):
    """ĝ of M sub-trajectories of λ states through PrefNet, with a fused backward.

    Forward: ``h1 = relu(x W1ᵀ + b1)``, ``h2 = relu(h1 W2ᵀ + b2)``,
    ``ĝ_m = w3 · Σ_t h2[m, t] + λ b3``, with x of shape (M·λ, d).
    Backward: the gradient reaching ``h2`` is ``dĝ_m w3`` for every t of
    sub-trajectory m; the ReLU masks are applied in place to the saved activations
    (their own values are no longer needed once the weight gradients that read them
    are taken), which saves two (M·λ, 256) allocations and passes per step.
    """

    @staticmethod
    def forward(  # type: ignore[override]
        ctx: torch.autograd.function.FunctionCtx,
        x: torch.Tensor,
        w1: torch.Tensor,
        b1: torch.Tensor,
        w2: torch.Tensor,
        b2: torch.Tensor,
        w3: torch.Tensor,
        b3: torch.Tensor,
        length: int,
    ) -> torch.Tensor:
        h1 = torch.addmm(b1, x, w1.t()).clamp_min_(0.0)
        h2 = torch.addmm(b2, h1, w2.t()).clamp_min_(0.0)
        summed = h2.view(-1, length, h2.shape[1]).sum(dim=1)
        g = torch.mv(summed, w3[0]) + length * b3[0]
        ctx.save_for_backward(x, w1, w2, w3, h1, h2, summed)
        ctx.length = length  # type: ignore[attr-defined]
        return g

    @staticmethod
    @torch.autograd.function.once_differentiable
    def backward(  # type: ignore[override]
        ctx: torch.autograd.function.FunctionCtx, grad_g: torch.Tensor
    ) -> tuple[torch.Tensor | None, ...]:
        x, w1, w2, w3, h1, h2, summed = ctx.saved_tensors  # type: ignore[attr-defined]
        length: int = ctx.length  # type: ignore[attr-defined]
        grad_w3 = (grad_g @ summed).unsqueeze(0)
        grad_b3 = (grad_g.sum() * length).reshape(1)
        grad_summed = torch.outer(grad_g, w3[0])  # (M, H): dĝ/dh2 for every t of m
        grad_z2 = h2.sign_()  # ReLU mask, in place (h2 >= 0)
        grad_z2.view(-1, length, h2.shape[1]).mul_(grad_summed.unsqueeze(1))
        grad_w2 = grad_z2.t() @ h1
        grad_b2 = grad_z2.sum(dim=0)
        grad_z1 = grad_z2 @ w2
        grad_z1.mul_(h1.sign_())  # ReLU mask, in place (h1 >= 0, used above)
        grad_w1 = grad_z1.t() @ x
        grad_b1 = grad_z1.sum(dim=0)
        grad_x = grad_z1 @ w1 if ctx.needs_input_grad[0] else None  # type: ignore[attr-defined]
        return grad_x, grad_w1, grad_b1, grad_w2, grad_b2, grad_w3, grad_b3, None


@torch.no_grad()
def predict_state_rewards(net: PrefNet, states: np.ndarray, batch_size: int = 65_536) -> np.ndarray:
    """Per-step predicted rewards r̂ for a (..., F) array of inputs; float32, shape (...)."""
    array = np.asarray(states, dtype=np.float32)
    flat_array = np.ascontiguousarray(array.reshape(-1, array.shape[-1]))
    if not flat_array.flags.writeable:  # e.g. a Trajectory's read-only states
        flat_array = flat_array.copy()
    flat = torch.from_numpy(flat_array)
    was_training = net.training
    net.eval()
    try:
        chunks = [net(flat[i : i + batch_size]) for i in range(0, flat.shape[0], batch_size)]
    finally:
        net.train(was_training)
    out = torch.cat(chunks) if chunks else torch.empty(0)
    return out.numpy().reshape(array.shape[:-1])


@torch.no_grad()
def predict_returns(
    net: PrefNet,
    trajectories: Sequence[Trajectory] | np.ndarray,
    batch_size: int = 32,
) -> np.ndarray:
    """Predicted return ĝ_{t_i} = Σ_t r̂ of every trajectory (eqs. 5.2a-5.3a), float64 (N,).

    ``trajectories`` is a sequence of :class:`Trajectory` (lengths may differ; each read
    as the net's inputs, :func:`~snake_trex.preference.reward_inputs.trajectory_inputs`)
    or a (N, Λ, F) array of inputs.  Evaluated ``batch_size`` trajectories at a time
    without gradients; per-step outputs are summed in float64.
    """
    if isinstance(trajectories, np.ndarray):
        if trajectories.ndim != 3:
            raise ValueError(f"expected inputs (N, Λ, F), got {trajectories.shape}")
        state_list: list[np.ndarray] = list(trajectories)
    else:
        state_list = [trajectory_inputs(t, net.layout) for t in trajectories]
    result = np.empty(len(state_list), dtype=np.float64)
    for start in range(0, len(state_list), batch_size):
        chunk = state_list[start : start + batch_size]
        if len({s.shape for s in chunk}) == 1:
            rewards = predict_state_rewards(net, np.stack(chunk))
            result[start : start + len(chunk)] = rewards.astype(np.float64).sum(axis=1)
        else:
            for j, states in enumerate(chunk):
                result[start + j] = predict_state_rewards(net, states).astype(np.float64).sum()
    return result


def _first_line(exc: BaseException) -> str:
    """The first line of an exception's message, or its type when the message is empty."""
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


def save_prefnet(path: str | os.PathLike[str], net: PrefNet) -> None:
    """Save ``net.state_dict()`` to ``path`` atomically (temp file + ``os.replace``)."""
    state = {name: tensor.detach().cpu().clone() for name, tensor in net.state_dict().items()}
    atomic_write(path, lambda handle: torch.save(state, handle))


def _stored_layout(path: Path, state: dict[str, torch.Tensor], size: int) -> InputLayout:
    """The layout a net file says its inputs have (popped from ``state``); a net saved
    before layouts existed reads the observation (of its first layer's size)."""
    stored = state.pop(_LAYOUT_BUFFER, None)
    if stored is None:
        return InputLayout("observation", size)
    if stored.dtype != torch.int64 or stored.shape != (3,) or int(stored[0]) not in _KINDS:
        raise PrefNetFileError(
            f"{path}: {_LAYOUT_BUFFER} must be int64 (code, D, A) with a code of {INPUT_CODES}"
        )
    code, obs_dim, action_dim = (int(v) for v in stored)
    try:
        layout = InputLayout(_KINDS[code], obs_dim, action_dim)
    except ValueError as err:
        raise PrefNetFileError(f"{path}: {_LAYOUT_BUFFER}: {err}") from None
    if layout.size != size:
        raise PrefNetFileError(
            f"{path}: {layout.describe()}, but its first layer reads {size} values"
        )
    return layout


def load_prefnet(
    path: str | os.PathLike[str],
    obs_dim: int | None = None,
    hidden_dim: int = HIDDEN_DIM,
    inputs: str | None = None,
    action_dim: int | None = None,
) -> PrefNet:
    """Load a PrefNet saved by :func:`save_prefnet` (``torch.load(weights_only=True)``).

    ``obs_dim`` is the observation size the caller's task has, ``inputs`` what the
    caller's reward reads (``reward_net.inputs``) and ``action_dim`` the task's action
    size (checked for a net reading actions); None: the file's own, so any net loads.
    Returns the network in eval mode.

    Raises:
        PrefNetFileError: naming the file, if it is missing, corrupt or truncated, not a
            state dict, a net of other inputs, observations or actions than the
            caller's, or its keys or tensor shapes do not match its ``PrefNet``.
    """
    path = Path(path)
    if not path.is_file():
        raise PrefNetFileError(f"{path}: PrefNet weights file does not exist")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except (RuntimeError, EOFError, OSError, pickle.UnpicklingError, zipfile.BadZipFile) as exc:
        raise PrefNetFileError(
            f"{path}: cannot read PrefNet weights (corrupt or truncated?): {_first_line(exc)}"
        ) from exc
    except Exception as exc:
        raise PrefNetFileError(f"{path}: cannot read PrefNet weights: {_first_line(exc)}") from exc
    if not isinstance(state, dict) or not all(isinstance(v, torch.Tensor) for v in state.values()):
        raise PrefNetFileError(
            f"{path}: expected a state_dict of tensors, got {type(state).__name__}"
        )
    first = state.get("layers.0.weight")
    stored_size = int(first.shape[1]) if first is not None and first.ndim == 2 else OBS_DIM
    layout = _stored_layout(path, state, stored_size)
    if inputs is not None and layout.inputs != inputs:
        raise PrefNetFileError(
            f"{path}: a reward net trained on reward_net.inputs {layout.inputs!r}, but the "
            f"reward here reads {inputs!r} (nets of one input kind only)"
        )
    if obs_dim is not None and layout.obs_dim != obs_dim:
        raise PrefNetFileError(
            f"{path}: a reward net for observations of size {layout.obs_dim}, but the task's "
            f"observations have size {obs_dim} (a net of another task?)"
        )
    if action_dim is not None and layout.reads_actions and layout.action_dim != action_dim:
        raise PrefNetFileError(
            f"{path}: a reward net for actions of size {layout.action_dim}, but the task's "
            f"actions have size {action_dim} (a net of another task?)"
        )
    net = PrefNet.for_layout(layout, hidden_dim)
    state[_LAYOUT_BUFFER] = net.input_layout.clone()  # checked above
    expected = net.state_dict()
    for name in (*_NORMALIZATION_BUFFERS, _MASK_BUFFER):  # nets saved before these existed
        state.setdefault(name, expected[name].clone())  # no z-score, no mask
    missing = sorted(set(expected) - set(state))
    unexpected = sorted(set(state) - set(expected))
    if missing or unexpected:
        raise PrefNetFileError(
            f"{path}: state_dict keys do not match PrefNet: missing {missing}, "
            f"unexpected {unexpected}"
        )
    for name, tensor in expected.items():
        if name == _LAYOUT_BUFFER:
            continue
        if state[name].shape != tensor.shape:
            raise PrefNetFileError(
                f"{path}: {name} has shape {tuple(state[name].shape)}, PrefNet({layout.size}, "
                f"{hidden_dim}) needs {tuple(tensor.shape)}"
            )
        if not torch.is_floating_point(state[name]) or not bool(torch.isfinite(state[name]).all()):
            raise PrefNetFileError(f"{path}: {name} is not a finite floating-point tensor")
    mask = state[_MASK_BUFFER]
    if not bool(((mask == 0) | (mask == 1)).all()):
        raise PrefNetFileError(f"{path}: {_MASK_BUFFER} must hold only 0 (masked) and 1 (kept)")
    net.load_state_dict(
        {k: v if k == _LAYOUT_BUFFER else v.to(torch.float32) for k, v in state.items()}
    )
    net.eval()
    return net
