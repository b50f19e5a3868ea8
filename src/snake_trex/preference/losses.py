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

``plackett_luce`` (listwise; beyond the thesis, its outlook's "more sophisticated ranking
losses")
    The negative log-likelihood of the tuple's order under the Plackett-Luce model with
    scores ĝ: the members are drawn best first, each with probability
    ``exp ĝ_i / Σ_{j not yet drawn} exp ĝ_j``, so a strict order π (π_1 the best) has
    ``log P(π) = Σ_i [ĝ_{π_i} - log Σ_{l >= i} exp ĝ_{π_l}]``.  The order is the labels':
    a member with a higher label is ranked above one with a lower label.  **Tie rule**:
    members with equal labels (eq. 4.2a's ``[0, 1, 1]``: the best two tied) are unordered
    among themselves, and the likelihood is that of the labels' weak order, the sum of
    ``P(π)`` over every strict order π that respects it (``[0, 1, 1]``: the probability
    that the member labelled 0 is drawn last; ``[0, 0, 1]``: that the 1 is drawn first,
    the softmax of T-REX).  A strict order (the triplet tie label ``[0, 0.5, 1]``, T-REX's
    orders by return) has exactly one.  For a pair it is Bradley-Terry.  A tuple whose
    labels are all equal gives no order and raises ValueError.  The k! orders are
    enumerated, so k <= :data:`PLACKETT_LUCE_MAX_K`.  Invariant to adding a constant to
    every ĝ of a tuple, as Bradley-Terry.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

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
        needs_order: the loss reads the labels as an order of the tuple's members
            (Plackett-Luce), so an approach whose labels give no order
            (:attr:`snake_trex.preference.approaches.Approach.orders`) cannot feed it.
    """

    name: str
    fn: LossFunction
    tuple_sizes: frozenset[int] | None = None
    description: str = ""
    needs_order: bool = False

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


PLACKETT_LUCE_MAX_K = 6
"""Largest tuple :func:`plackett_luce` takes (it enumerates the k! = 720 orders)."""


@cache
def _orders(k: int) -> torch.Tensor:
    """(k!, k) int64: every strict order of k members, ``[p, i]`` the member at place i."""
    return torch.tensor(list(itertools.permutations(range(k))), dtype=torch.int64)


def plackett_luce(g_hat: torch.Tensor, labels: torch.Tensor) -> torch.Tensor:
    """Listwise loss: mean over tuples of ``-log P(labels' weak order | ĝ)`` under
    Plackett-Luce (module docstring); ties are summed over, all-equal labels refused."""
    if not bool(torch.all(torch.isfinite(labels))):
        raise ValueError("plackett_luce needs finite labels")
    no_order = labels.amax(dim=1) == labels.amin(dim=1)
    if bool(no_order.any()):
        raise ValueError(
            f"plackett_luce: {int(no_order.sum())} tuple(s) whose labels are all equal "
            "give no order"
        )
    orders = _orders(g_hat.shape[1]).to(g_hat.device)
    g = g_hat[:, orders]  # (B, k!, k): ĝ in each order's places
    y = labels[:, orders]
    respects = torch.all(y[..., :-1] >= y[..., 1:], dim=-1)  # (B, k!)
    # log Σ_{l >= i} exp ĝ_{π_l}: the normaliser of the i-th draw
    remaining = torch.logcumsumexp(g.flip(-1), dim=-1).flip(-1)
    log_p = (g - remaining).sum(dim=-1).masked_fill(~respects, -torch.inf)
    return -torch.logsumexp(log_p, dim=1).mean()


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
register_loss(
    Loss(
        name="plackett_luce",
        fn=plackett_luce,
        tuple_sizes=frozenset(range(2, PLACKETT_LUCE_MAX_K + 1)),
        description="Plackett-Luce likelihood of the tuple's order (listwise; Bradley-Terry "
        "for pairs)",
        needs_order=True,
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
