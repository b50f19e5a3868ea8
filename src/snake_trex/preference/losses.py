"""Losses on the predicted returns ĝ of a tuple (section 4.3) and the tuple accuracy.

Every loss maps predicted returns ``g_hat`` of shape (B, k) (raw logits, the sum of
PrefNet's per-state outputs) and labels of shape (B, k) to a scalar, averaged over the
batch.  Registered losses:

``thesis_bce`` (default, section 4.3, eq. 2.23a)
    Sigmoid on each ĝ and binary cross-entropy against that member's label, averaged
    over all B * k members ("multi-label classification").  Computed with
    ``binary_cross_entropy_with_logits``, which equals sigmoid + BCE but is stable for
    large |ĝ|.  Works for any k and soft labels (the 0.5 of the triplet tie rule).
    Unlike Bradley-Terry it is not invariant to adding a constant to all ĝ: it pushes
    preferred members' ĝ to +inf and the others' to -inf in absolute terms.

``bradley_terry`` (T-REX, Brown et al. 2019)
    Softmax cross-entropy over the k summed returns with the target the member
    labelled 1: ``-log(exp ĝ_w / Σ_j exp ĝ_j)``.  Defined for pairs only (k = 2) with
    one-hot labels; any other tuple size raises ValueError (triplet labels such as
    ``[0, 1, 1]`` have no single winner).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import torch
import torch.nn.functional as F

from snake_trex.registry import Registry

LossFunction = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


@dataclass(frozen=True)
class Loss:
    """A registered loss.

    Attributes:
        name: registry key.
        fn: ``(g_hat (B, k), labels (B, k)) -> scalar``.
        tuple_sizes: the k it supports, or None for any.
        description: one line for help texts.
    """

    name: str
    fn: LossFunction
    tuple_sizes: frozenset[int] | None = None
    description: str = ""

    def check_tuple_size(self, k: int) -> None:
        """Raise ValueError if this loss is not defined for tuples of size ``k``."""
        if self.tuple_sizes is not None and k not in self.tuple_sizes:
            sizes = sorted(self.tuple_sizes)
            raise ValueError(
                f"loss {self.name!r} is defined for tuple sizes {sizes} only, got k = {k}"
            )

    def __call__(self, g_hat: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
        if g_hat.shape != labels.shape or g_hat.ndim != 2:
            raise ValueError(
                f"g_hat and labels must both have shape (B, k), got "
                f"{tuple(g_hat.shape)} and {tuple(labels.shape)}"
            )
        self.check_tuple_size(g_hat.shape[1])
        return self.fn(g_hat, labels.to(g_hat.dtype))


LOSSES: Registry[Loss] = Registry("loss")
"""Registry of losses by name."""
register_loss = LOSSES.register
get_loss = LOSSES.get_item


def thesis_bce(g_hat: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """Section 4.3: mean over members of BCE(sigmoid(ĝ), y) (eq. 2.23a)."""
    return F.binary_cross_entropy_with_logits(g_hat, labels, reduction="mean")


def bradley_terry(g_hat: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """T-REX loss: mean over pairs of ``-log softmax(ĝ)[winner]``; one-hot labels."""
    if not bool(torch.all((labels == 0) | (labels == 1))) or not bool(
        torch.all(labels.sum(dim=1) == 1)
    ):
        raise ValueError("bradley_terry needs one-hot labels (exactly one member labelled 1)")
    return F.cross_entropy(g_hat, labels.argmax(dim=1), reduction="mean")


DEFAULT_LOSS = "thesis_bce"

register_loss(
    Loss(
        name="thesis_bce",
        fn=thesis_bce,
        tuple_sizes=None,
        description="sigmoid + binary cross-entropy per member (thesis, section 4.3)",
    )
)
register_loss(
    Loss(
        name="bradley_terry",
        fn=bradley_terry,
        tuple_sizes=frozenset({2}),
        description="softmax cross-entropy over a pair's returns (T-REX)",
    )
)


def tuple_correct(g_hat: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """Per tuple: does the predicted order of ĝ match the labels?  (B,) bool.

    A tuple counts as correct when every member with a higher label than another also
    has a strictly higher ĝ.  Members with equal labels are not compared.  For pairs
    this is "the member labelled 1 has the larger ĝ"; for a triplet labelled
    ``[0, 1, 1]`` it is "the 0 member has the smallest ĝ"; for ``[0, 0.5, 1]`` the full
    order must match.
    """
    higher_label = labels[:, :, None] > labels[:, None, :]
    higher_g = g_hat[:, :, None] > g_hat[:, None, :]
    return torch.all(~higher_label | higher_g, dim=(1, 2))


def accuracy(g_hat: torch.Tensor, labels: torch.Tensor) -> float:
    """Fraction of tuples whose predicted order matches the labels (:func:`tuple_correct`)."""
    if g_hat.shape[0] == 0:
        return float("nan")
    return float(tuple_correct(g_hat, labels).float().mean())
