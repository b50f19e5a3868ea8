"""Training a PrefNet on a preference dataset (section 4.3, table A.3).

Thesis settings (table A.3): 90/10 train/validation split, Adam, learning rate 5e-5,
15 epochs.  The thesis does not state the rest; this implementation's choices:

* **Split**: a seeded random permutation of the tuples; the first
  ``floor(0.9 * M)`` are trained on, the rest validate.
* **Batch size 64 tuples** (:data:`DEFAULT_BATCH_SIZE`): one batch of pairs is
  64 x 2 x 50 = 6,400 states, one flattened matrix product per layer; large enough to
  keep the matrix units busy on a CPU core, small enough to give 141 Adam steps per
  epoch (2,115 in total) at the small thesis learning rate.  (T-REX itself used one
  pair per step, several times slower per epoch on a CPU.)
* **Shuffling**: the training tuples are reshuffled every epoch with a
  ``torch.Generator`` seeded from ``seed``; the last batch may be smaller.
* **Kept weights**: those of the epoch with the lowest validation loss (the earliest
  such epoch on ties), ``keep="best_val_loss"``; ``keep="last"`` keeps the final
  epoch.  Validation tuples share sub-trajectories with training tuples, so this is a
  guard against a late divergence or a noisy last epoch rather than real early
  stopping.  :attr:`TrainHistory.kept_epoch` records which epoch was kept.
* **Metrics**: training loss/accuracy are the running means over the epoch's batches
  (weights changing during the epoch); validation loss/accuracy are computed after
  the epoch with the weights at its end.  Accuracy is the fraction of tuples whose
  predicted order matches the labels (:func:`snake_trex.preference.losses.tuple_correct`).
* **Precision**: weights, activations and gradients are float32.  Training runs
  under ``torch.set_float32_matmul_precision(config.matmul_precision)``, default
  ``"medium"``: on CPUs with bfloat16 units (AMX / AVX512-BF16, like this project's
  machines) oneDNN then forms the matrix products from bfloat16-rounded operands with
  float32 accumulation -- the CPU analogue of TF32 -- which brings paper-scale training
  from ~65 s to ~35 s on one core here, with the same validation loss to 4 decimals
  on the benchmark's synthetic data.
  CPUs without such units compute in plain float32.  ``matmul_precision="highest"``
  gives plain float32 everywhere.  The previous global setting is restored after
  training, so predictions made afterwards (:func:`snake_trex.preference.prefnet.predict_returns`)
  use the caller's precision (float32 by default).
* **Determinism**: the initial weights come from ``torch.manual_seed(seed)`` inside
  ``torch.random.fork_rng`` (the caller's global RNG state is left untouched) and all
  shuffling from a dedicated generator, so the same seed and data give identical
  weights (with the same number of torch threads).
* **Input mask** (beyond the thesis, issue 20 (g)): ``config.masked_inputs`` names
  snake input groups (:data:`snake_trex.envs.input_groups.SNAKE_GROUPS`) the net must not
  read; :meth:`PrefNet.set_input_mask` is applied before the first step and again to the
  kept weights (the masked first-layer columns are zero in the returned net). An empty
  tuple is the thesis' net, with the same weights as before the mask existed. The groups
  name observation columns: with ``inputs`` other than ``observation`` each group is
  masked in every observation of the net's inputs (both of a transition), and the
  action is never masked (:func:`snake_trex.preference.reward_inputs.expand_mask`).
* **Inputs** (beyond the thesis, issue 28): ``config.inputs`` is what the net reads of a
  step; the dataset's tuples must hold those inputs (their ``layout``), and the net is
  built for that layout (:mod:`snake_trex.preference.reward_inputs`).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field

import numpy as np
import torch

from snake_trex.envs.input_groups import SNAKE_OBS_DIM, input_mask
from snake_trex.preference.approaches import PreferenceDataset
from snake_trex.preference.losses import Loss, get_loss, tuple_correct
from snake_trex.preference.prefnet import PrefNet
from snake_trex.preference.reward_inputs import InputLayout, expand_mask
from snake_trex.preference.train_config import TrainConfig

logger = logging.getLogger(__name__)


@dataclass
class TrainHistory:
    """Per-epoch training record returned by :func:`train_prefnet`."""

    train_loss: list[float] = field(default_factory=list)
    val_loss: list[float] = field(default_factory=list)
    train_accuracy: list[float] = field(default_factory=list)
    val_accuracy: list[float] = field(default_factory=list)
    epoch_seconds: list[float] = field(default_factory=list)
    kept_epoch: int = -1
    """0-based index of the epoch whose weights were returned."""
    n_train: int = 0
    n_val: int = 0

    def to_dict(self) -> dict[str, object]:
        """JSON-friendly copy."""
        return {
            "train_loss": list(self.train_loss),
            "val_loss": list(self.val_loss),
            "train_accuracy": list(self.train_accuracy),
            "val_accuracy": list(self.val_accuracy),
            "epoch_seconds": list(self.epoch_seconds),
            "kept_epoch": self.kept_epoch,
            "n_train": self.n_train,
            "n_val": self.n_val,
        }


def split_indices(
    n: int, split_ratio: float, generator: torch.Generator
) -> tuple[torch.Tensor, torch.Tensor]:
    """Seeded random train/validation split of ``n`` tuples (section 4.3, 0.9/0.1)."""
    n_train = math.floor(split_ratio * n)
    if n_train < 1 or n - n_train < 1:
        raise ValueError(
            f"{n} tuples with split_ratio {split_ratio} leave {n_train} for training and "
            f"{n - n_train} for validation; need at least one of each"
        )
    perm = torch.randperm(n, generator=generator)
    return perm[:n_train], perm[n_train:]


def _tensors(dataset: PreferenceDataset) -> tuple[torch.Tensor, torch.Tensor]:
    states = dataset.states
    if not states.flags.writeable or not states.flags.c_contiguous:
        states = np.array(states, dtype=np.float32, order="C")
    labels = np.ascontiguousarray(dataset.labels, dtype=np.float32)
    return torch.from_numpy(states), torch.from_numpy(labels.copy())


@torch.no_grad()
def evaluate(
    net: PrefNet,
    states: torch.Tensor,
    labels: torch.Tensor,
    loss: Loss,
    batch_size: int = 1024,
) -> tuple[float, float]:
    """Mean loss and accuracy of ``net`` on tuples ``states`` (M, k, λ, F), ``labels`` (M, k)."""
    was_training = net.training
    net.eval()
    total_loss = 0.0
    correct = 0
    try:
        for start in range(0, states.shape[0], batch_size):
            g_hat = net.returns(states[start : start + batch_size])
            y = labels[start : start + batch_size]
            total_loss += float(loss(g_hat, y)) * y.shape[0]
            correct += int(tuple_correct(g_hat, y).sum())
    finally:
        net.train(was_training)
    n = states.shape[0]
    return total_loss / n, correct / n


def _progress_bar(enabled: bool, total: int):  # pragma: no cover - cosmetic
    if not enabled:
        return None
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

    bar = Progress(
        "[progress.description]{task.description}",
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
    )
    bar.start()
    bar.add_task("training PrefNet", total=total)
    return bar


def _input_mask(masked: tuple[str, ...], layout: InputLayout) -> tuple[float, ...] | None:
    """The net's input mask for ``masked`` groups, or None when nothing is masked."""
    if not masked:
        return None
    if layout.obs_dim != SNAKE_OBS_DIM:
        raise ValueError(
            f"masked_inputs: the snake's input groups need {SNAKE_OBS_DIM} values per "
            f"observation, the dataset's observations have {layout.obs_dim}"
        )
    return expand_mask(layout, input_mask(masked))


def dataset_layout(dataset: PreferenceDataset, config: TrainConfig) -> InputLayout:
    """The layout of the dataset's inputs; ValueError unless it is ``config.inputs``."""
    layout = dataset.layout or InputLayout("observation", dataset.states.shape[-1])
    if layout.inputs != config.inputs:
        raise ValueError(
            f"reward_net.inputs is {config.inputs!r}, but the tuples hold {layout.describe()}"
        )
    return layout


def _prepare(
    dataset: PreferenceDataset, config: TrainConfig
) -> tuple[Loss, torch.Tensor, torch.Tensor]:
    """The loss, states and labels of ``dataset``, checked for this loss up front."""
    loss = get_loss(config.loss)  # a name the registry knows (validation stays torch-free)
    loss.check_tuple_size(dataset.tuple_size)
    states, labels = _tensors(dataset)
    loss(torch.zeros_like(labels), labels)  # validates the labels for this loss up front
    return loss, states, labels


def _fit(
    net: PrefNet,
    states: torch.Tensor,
    labels: torch.Tensor,
    split: tuple[torch.Tensor, torch.Tensor],
    loss: Loss,
    config: TrainConfig,
    epochs: int,
    keep: str,
    generator: torch.Generator,
    progress: bool,
) -> TrainHistory:
    """Adam on ``net`` for ``epochs`` epochs of the training tuples (shuffled by
    ``generator``), validated after each; the kept epoch's weights are left in ``net``."""
    train_idx, val_idx = split
    val_states, val_labels = states[val_idx], labels[val_idx]
    optimizer = torch.optim.Adam(net.parameters(), lr=config.lr, weight_decay=config.weight_decay)

    history = TrainHistory(n_train=int(train_idx.numel()), n_val=int(val_idx.numel()))
    previous_precision = torch.get_float32_matmul_precision()
    torch.set_float32_matmul_precision(config.matmul_precision)
    best_state: dict[str, torch.Tensor] | None = None
    best_val = math.inf
    n_batches = math.ceil(train_idx.numel() / config.batch_size)
    bar = _progress_bar(progress, epochs * n_batches)
    try:
        for epoch in range(epochs):
            started = time.perf_counter()
            net.train()
            order = train_idx[torch.randperm(train_idx.numel(), generator=generator)]
            loss_sum = 0.0
            correct = 0
            for start in range(0, order.numel(), config.batch_size):
                batch = order[start : start + config.batch_size]
                g_hat = net.returns(states[batch])
                y = labels[batch]
                value = loss(g_hat, y)
                optimizer.zero_grad(set_to_none=True)
                value.backward()
                optimizer.step()
                loss_sum += float(value.detach()) * batch.numel()
                correct += int(tuple_correct(g_hat.detach(), y).sum())
                if bar is not None:
                    bar.advance(bar.task_ids[0])
            val_loss, val_acc = evaluate(net, val_states, val_labels, loss, config.eval_batch_size)
            history.train_loss.append(loss_sum / order.numel())
            history.train_accuracy.append(correct / order.numel())
            history.val_loss.append(val_loss)
            history.val_accuracy.append(val_acc)
            history.epoch_seconds.append(time.perf_counter() - started)
            logger.info(
                "epoch %d/%d: train loss %.4f acc %.4f | val loss %.4f acc %.4f | %.1f s",
                epoch + 1,
                epochs,
                history.train_loss[-1],
                history.train_accuracy[-1],
                val_loss,
                val_acc,
                history.epoch_seconds[-1],
            )
            if not math.isfinite(history.train_loss[-1]):
                raise FloatingPointError(f"training loss became non-finite in epoch {epoch + 1}")
            if keep == "best_val_loss" and val_loss < best_val:
                best_val = val_loss
                best_state = {k: v.detach().clone() for k, v in net.state_dict().items()}
                history.kept_epoch = epoch
    finally:
        torch.set_float32_matmul_precision(previous_precision)
        if bar is not None:
            bar.stop()
    if keep == "last" or best_state is None:
        history.kept_epoch = epochs - 1
    else:
        net.load_state_dict(best_state)
    net.eval()
    return history


def train_prefnet(
    dataset: PreferenceDataset,
    config: TrainConfig,
    seed: int = 0,
    progress: bool = False,
) -> tuple[PrefNet, TrainHistory]:
    """Train a PrefNet on ``dataset`` (section 4.3) and return it with its history.

    Args:
        dataset: labelled tuples from :func:`snake_trex.preference.approaches.build_dataset`.
        config: hyperparameters (``params.yaml`` section ``reward_net``, table A.3).
        seed: seeds the weight initialisation, the split and the shuffling.
        progress: show a rich progress bar over the batches.

    Returns:
        The network (kept epoch's weights, in eval mode) and the per-epoch history.
        Per-epoch metrics are also logged at INFO level on this module's logger.
    """
    loss, states, labels = _prepare(dataset, config)
    layout = dataset_layout(dataset, config)
    mask = _input_mask(config.masked_inputs, layout)
    generator = torch.Generator().manual_seed(seed)
    split = split_indices(len(dataset), config.split_ratio, generator)
    with torch.random.fork_rng(devices=[]):
        torch.manual_seed(seed)
        net = PrefNet.for_layout(layout)
    if config.input_normalization == "zscore":
        net.set_input_normalization(dataset.states)
    if mask is not None:
        net.set_input_mask(mask)
    history = _fit(
        net, states, labels, split, loss, config, config.epochs, config.keep, generator, progress
    )
    if mask is not None:  # the kept weights' masked columns: zero, whatever the optimiser did
        net.set_input_mask(mask)
    return net, history


def fine_tune_prefnet(
    net: PrefNet, dataset: PreferenceDataset, config: TrainConfig, epochs: int, seed: int
) -> TrainHistory:
    """Go on training ``net`` in place on ``dataset`` for ``epochs`` epochs (issue 20 (h)).

    The relabelling rounds' update: the same loss, optimiser settings, batches and split
    rule as :func:`train_prefnet`, a fresh Adam, the split and shuffling seeded by
    ``seed``; the last epoch's weights are kept (the new labels must take effect), and
    the input normalisation the net was trained with stays as it is.
    """
    if epochs < 1:
        raise ValueError(f"epochs must be >= 1, got {epochs}")
    layout = dataset_layout(dataset, config)
    if layout != net.layout:
        raise ValueError(f"the net reads {net.layout.describe()}, the tuples {layout.describe()}")
    loss, states, labels = _prepare(dataset, config)
    generator = torch.Generator().manual_seed(seed)
    split = split_indices(len(dataset), config.split_ratio, generator)
    for p in net.parameters():
        p.requires_grad_(True)
    history = _fit(net, states, labels, split, loss, config, epochs, "last", generator, False)
    mask = _input_mask(config.masked_inputs, layout)
    if mask is not None:  # as train_prefnet: the masked columns stay zero
        net.set_input_mask(mask)
    return history
