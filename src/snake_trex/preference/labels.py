"""Tuple labels of section 4.2 (eqs. 4.1a and 4.2a) and the monotonicity check (phase 3).

All functions are pure functions of integer timesteps.  The labelled quantity is the
*total timestep* ``t_i + l_k`` of each member of a tuple (section 4.2, phase 2); the
monotonicity check additionally labels the same tuple by the starts ``l_k`` alone.

Rules, with Ω the multiset of the tuple's timesteps and ω one member's timestep:

* ``label_pair`` (eq. 4.1a): 1 if ω = max(Ω), else 0.  For two distinct timesteps this
  is one-hot with the 1 on the later one.
* ``label_triplet`` (eq. 4.2a): 1 if ω = max(Ω); otherwise 0 if ω = min(Ω); otherwise
  (the middle member) 1 if it is closer to the max than to the min, 0 if it is closer
  to the min.  **Tie rule** (the case eq. 4.2a leaves open): a middle member exactly
  equidistant from max and min gets :data:`TRIPLET_TIE_LABEL` = 0.5 -- it is as much
  like the best member as like the worst, and 0.5 is the BCE target that expresses it.
* Repeated values (possible only when labelling by starts, since tuple members have
  unique total timesteps): every member equal to the max gets 1 (the max clause is
  checked first, as eq. 4.2a lists it), every member equal to the min and not to the
  max gets 0.  So a pair of equal starts is labelled ``[1, 1]``.

* ``label_ranks`` (beyond the thesis; T-REX's labels for tuples longer than two): each
  member's rank in its tuple over k - 1, so the worst member gets 0, the best 1 and a
  triplet's middle one 0.5 -- the full order, which Plackett-Luce reads as such.  For
  pairs it is eq. 4.1a.  Equal values share their mean rank (equal labels).

Labels never decrease as the timestep increases within a tuple.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike

TRIPLET_TIE_LABEL = 0.5
"""Label of a triplet's middle member equidistant from max and min (eq. 4.2a tie)."""

LabelFunction = Callable[[np.ndarray], np.ndarray]
"""Maps (M, k) integer timesteps to (M, k) float32 labels."""


def _as_tuples(timesteps: ArrayLike, k: int, name: str) -> np.ndarray:
    array = np.asarray(timesteps)
    if array.ndim != 2 or array.shape[1] != k:
        raise ValueError(f"{name} expects timesteps of shape (M, {k}), got {array.shape}")
    if array.dtype.kind not in "iu":
        if array.size and not np.all(np.equal(np.mod(array, 1), 0)):
            raise ValueError(f"{name} expects integer timesteps, got {array.dtype}")
        array = array.astype(np.int64)
    return array.astype(np.int64, copy=False)


def label_pairs(timesteps: ArrayLike) -> np.ndarray:
    """Eq. 4.1a applied to every member of M pairs: (M, 2) timesteps -> (M, 2) labels."""
    t = _as_tuples(timesteps, 2, "label_pairs")
    return (t == t.max(axis=1, keepdims=True)).astype(np.float32)


def label_triplets(timesteps: ArrayLike) -> np.ndarray:
    """Eq. 4.2a applied to every member of M triplets: (M, 3) -> (M, 3) labels.

    The middle member equidistant from max and min gets :data:`TRIPLET_TIE_LABEL`.
    """
    t = _as_tuples(timesteps, 3, "label_triplets")
    hi = t.max(axis=1, keepdims=True)
    lo = t.min(axis=1, keepdims=True)
    to_hi = np.abs(t - hi)
    to_lo = np.abs(t - lo)
    middle = np.where(to_hi < to_lo, 1.0, np.where(to_hi > to_lo, 0.0, TRIPLET_TIE_LABEL))
    labels = np.where(t == hi, 1.0, np.where(t == lo, 0.0, middle))
    return labels.astype(np.float32)


def label_ranks(keys: ArrayLike) -> np.ndarray:
    """(M, k) integer keys -> (M, k) float32 labels ``rank / (k - 1)`` within each tuple
    (0 the lowest key, 1 the highest; ties share their mean rank).  Equals
    :func:`label_pairs` for k = 2."""
    t = np.asarray(keys)
    if t.ndim != 2 or t.shape[1] < 2:
        raise ValueError(f"label_ranks expects keys of shape (M, k >= 2), got {t.shape}")
    t = _as_tuples(t, t.shape[1], "label_ranks")
    below = (t[:, :, None] > t[:, None, :]).sum(axis=2)
    equal = (t[:, :, None] == t[:, None, :]).sum(axis=2)
    return ((below + (equal - 1) / 2) / (t.shape[1] - 1)).astype(np.float32)


def label_pair(timesteps: Sequence[int] | np.ndarray) -> np.ndarray:
    """Eq. 4.1a for one pair: labels (2,) float32 of the members' total timesteps."""
    return label_pairs(np.asarray(timesteps)[None, :])[0]


def label_triplet(timesteps: Sequence[int] | np.ndarray) -> np.ndarray:
    """Eq. 4.2a for one triplet: labels (3,) float32 of the members' total timesteps."""
    return label_triplets(np.asarray(timesteps)[None, :])[0]


def pair_label(omega: int, omegas: Sequence[int]) -> float:
    """``label_pair(ω, Ω)`` of eq. 4.1a, written as the equation: 1 if ω = max(Ω)."""
    return 1.0 if omega == max(omegas) else 0.0


def triplet_label(omega: int, omegas: Sequence[int]) -> float:
    """``label_triplet(ω, Ω)`` of eq. 4.2a, written as the equation, plus the tie rule."""
    hi, lo = max(omegas), min(omegas)
    if omega == hi:
        return 1.0
    if omega == lo:
        return 0.0
    if abs(omega - hi) < abs(omega - lo):
        return 1.0
    if abs(omega - hi) > abs(omega - lo):
        return 0.0
    return TRIPLET_TIE_LABEL


def orders_agree(total_timesteps: ArrayLike, starts: ArrayLike) -> np.ndarray:
    """(M,) bool: do the members of each tuple have the same order by start as by total?

    For every two members a, b: ``sign(T_a - T_b) == sign(l_a - l_b)``.  Since tuple
    members have distinct total timesteps, equal starts count as disagreement.
    """
    totals = np.asarray(total_timesteps, dtype=np.int64)
    starts = np.asarray(starts, dtype=np.int64)
    if totals.shape != starts.shape or totals.ndim != 2:
        raise ValueError(
            f"need totals and starts of one shape (M, k), got {totals.shape}, {starts.shape}"
        )
    by_total = np.sign(totals[:, :, None] - totals[:, None, :])
    by_start = np.sign(starts[:, :, None] - starts[:, None, :])
    return np.all(by_total == by_start, axis=(1, 2))


def monotonic(label_fn: LabelFunction, total_timesteps: ArrayLike, starts: ArrayLike) -> np.ndarray:
    """Phase 3 of section 4.2, the monotonicity check: (M,) bool mask of kept tuples.

    The thesis "checks that the labeling of t_i, l_k matches the labeling l_k", so that
    no sub-trajectory "with higher total timestep t_i + l_k but lower episode start
    l_k gets included" ("the beginning of a trajectory might be worse than the end of
    the trajectory, even if the latter one is created by a worse policy").  Comparing
    label vectors alone does not achieve the stated purpose for triplets (two members
    labelled 0 can be in either order), and ordering alone is not "the labeling
    matches", so a tuple is kept only when both hold:

    1. :func:`orders_agree`: the members are in the same order by start as by total
       timestep, strictly -- a member with a higher total timestep has a strictly
       later start.  Equal starts are rejected (labelled by eq. 4.1a a pair of equal
       starts is ``[1, 1]``, which never matches a one-hot label either).
    2. ``label_fn(t_i + l_k) == label_fn(l_k)`` member by member.  For pairs this
       follows from 1; for triplets it also requires the middle member's distance rule
       to agree (closer to the max by total timestep and by start, or to the min by
       both, or equidistant by both).
    """
    totals = np.asarray(total_timesteps)
    starts = np.asarray(starts)
    if totals.shape != starts.shape:
        raise ValueError(f"shape mismatch: totals {totals.shape} vs starts {starts.shape}")
    same_labels = np.all(label_fn(totals) == label_fn(starts), axis=1)
    return same_labels & orders_agree(totals, starts)
