"""Ranking approaches (Pair, Triplet, NaiveTriplet) and the preference dataset builder.

Section 4.2.  An :class:`Approach` says how many sub-trajectories form a tuple, how a
tuple is labelled from its members' total timesteps, and whether the monotonicity
check (phase 3) filters the tuples.  Approaches live in a registry so later work can
add more with :func:`register_approach` without touching these:

========================  ====  ==========================  =============================
name                      k     labels                      monotonicity check (phase 3)
========================  ====  ==========================  =============================
``pair``                  2     eq. 4.1a on t_i + l_k       yes
``triplet``               3     eq. 4.2a on t_i + l_k       yes
``naive_triplet``         3     eq. 4.2a on t_i + l_k       no
``trex_pair``             2     eq. 4.1a on the return      no (T-REX, not the thesis)
``trex_triplet``          3     rank in the tuple, return   no (T-REX's labels, triplets)
========================  ====  ==========================  =============================

``trex_pair`` is T-REX's MuJoCo labelling (Brown et al. 2019; its code's default
``gt_traj_no_steps`` preferences): a pair of snippets from two different trajectories,
the one from the trajectory with the higher ground-truth return preferred.  It ranks by
the rank of the source trajectory's return (``ranks_by="return"``) instead of by the
total timestep; the thesis' approaches rank by timestep.  ``trex_triplet`` is the same
with three snippets from three trajectories of different returns, labelled by their
order (:func:`snake_trex.preference.labels.label_ranks`: 0, 0.5, 1 from the lowest
return to the highest), the tuples for the listwise Plackett-Luce loss.

Every registered approach's labels order a tuple's members (the best member's label is
above the worst's; eq. 4.2a leaves two members tied, which Plackett-Luce sums over), so
each can feed a loss that reads the labels as an order (``Approach.orders``).

D-REX's labels (Brown, Goo and Niekum 2019; beyond the thesis) rank by noise
(``ranks_by="noise"``): sub-trajectories of noise roll-outs of one checkpoint, the one
rolled out with less ε-greedy noise preferred. :mod:`snake_trex.preference.noise_ranking`
derives such an approach from any registered one (same k and label function, no
monotonicity check).

Tuple sampling (phases 1-3): the k members of a tuple are drawn uniformly, with
replacement, from the pool of sub-trajectories; a tuple whose members' total
timesteps ``t_i + l_k`` are not all distinct is redrawn, and so is a tuple the
approach's acceptance test rejects, so the dataset has exactly the requested number
of tuples.  The thesis builds ``ceil(S / k)`` tuples from S sub-trajectories: 10,000
pairs and 6,667 triplets from 20,000 (the thesis' 6,667 is ``ceil(20000 / 3)``; note
``20000 // 3`` would be 6,666).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import partial
from typing import Literal

import numpy as np

from snake_trex.preference.labels import (
    LabelFunction,
    label_pairs,
    label_ranks,
    label_triplets,
    monotonic,
)
from snake_trex.preference.reward_inputs import InputLayout
from snake_trex.preference.subtrajectories import (
    N_SUB,
    SUB_LEN,
    SubTrajectories,
    sample_subtrajectories,
)
from snake_trex.preference.trajectories import Trajectory
from snake_trex.registry import Registry

AcceptFunction = Callable[[np.ndarray, np.ndarray], np.ndarray]
"""Maps (M, k) total timesteps and (M, k) starts to a (M,) bool mask of kept tuples."""


@dataclass(frozen=True)
class Approach:
    """One way of building labelled tuples (section 4.2).

    Attributes:
        name: registry key.
        tuple_size: k, members per tuple.
        label_fn: (M, k) total timesteps -> (M, k) float32 labels.
        accept: optional filter on (total timesteps, starts); None keeps every tuple.
        description: one line for help texts.
        ranks_by: what the labels order: ``timestep`` (the thesis: ``t_i + l_k``),
            ``return`` (T-REX: the rank of the source trajectory's ground-truth return)
            or ``noise`` (D-REX: the rank of the source trajectory's noise level, less
            noise ranked higher; :func:`noise_ranks`).
        orders: the labels rank each tuple's best member above its worst, so they give
            an order for a listwise loss (``Loss.needs_order``); False for a rule that
            may label every member alike (a teacher's indifference, ``[0.5, 0.5]``).
    """

    name: str
    tuple_size: int
    label_fn: LabelFunction
    accept: AcceptFunction | None = None
    description: str = ""
    ranks_by: Literal["timestep", "return", "noise"] = "timestep"
    orders: bool = True

    def labels(self, total_timesteps: np.ndarray) -> np.ndarray:
        """Labels of (M, k) tuples of total timesteps."""
        return self.label_fn(total_timesteps)

    def accepts(self, total_timesteps: np.ndarray, starts: np.ndarray) -> np.ndarray:
        """(M,) bool mask of tuples this approach keeps."""
        if self.accept is None:
            return np.ones(np.shape(total_timesteps)[0], dtype=bool)
        return np.asarray(self.accept(total_timesteps, starts), dtype=bool)


APPROACHES: Registry[Approach] = Registry("approach")
"""Registry of approaches by name."""


def register_approach(approach: Approach) -> Approach:
    """Add ``approach`` to :data:`APPROACHES` (its tuples need at least two members)."""
    if approach.tuple_size < 2:
        raise ValueError(f"tuple_size must be >= 2, got {approach.tuple_size}")
    return APPROACHES.register(approach)


def get_approach(name: str | Approach) -> Approach:
    """Look up an approach by name (an :class:`Approach` is returned unchanged)."""
    return APPROACHES.get_item(name)


PAIR = register_approach(
    Approach(
        name="pair",
        tuple_size=2,
        label_fn=label_pairs,
        accept=partial(monotonic, label_pairs),
        description="pairs labelled by eq. 4.1a, monotonicity-checked",
    )
)
TRIPLET = register_approach(
    Approach(
        name="triplet",
        tuple_size=3,
        label_fn=label_triplets,
        accept=partial(monotonic, label_triplets),
        description="triplets labelled by eq. 4.2a, monotonicity-checked",
    )
)
NAIVE_TRIPLET = register_approach(
    Approach(
        name="naive_triplet",
        tuple_size=3,
        label_fn=label_triplets,
        accept=None,
        description="triplets labelled by eq. 4.2a, without the monotonicity check",
    )
)
TREX_PAIR = register_approach(
    Approach(
        name="trex_pair",
        tuple_size=2,
        label_fn=label_pairs,
        accept=None,
        description="pairs from two trajectories, the higher ground-truth return preferred (T-REX)",
        ranks_by="return",
    )
)
TREX_TRIPLET = register_approach(
    Approach(
        name="trex_triplet",
        tuple_size=3,
        label_fn=label_ranks,
        accept=None,
        description="triplets from three trajectories ordered by ground-truth return (T-REX's "
        "labels)",
        ranks_by="return",
    )
)


# --------------------------------------------------------------------------- dataset


@dataclass(frozen=True)
class PreferenceDataset:
    """Labelled tuples of sub-trajectories (the "final training data set" of 4.3).

    Attributes:
        states: (M, k, λ, F) float32, the reward net's inputs per step (``layout``; the
            observations, F = D, for the thesis' ``observation``).
        labels: (M, k) float32.
        total_timesteps: (M, k) int64, ``t_i + l_k`` of every member.
        starts: (M, k) int64, ``l_k`` of every member.
        members: (M, k) int64 indices of the members in the sub-trajectory pool.
        approach: name of the approach that built it.
        layout: what ``states`` holds per step (``reward_net.inputs``); None for the
            observations alone.
    """

    states: np.ndarray
    labels: np.ndarray
    total_timesteps: np.ndarray
    starts: np.ndarray
    members: np.ndarray = field(repr=False)
    approach: str = ""
    layout: InputLayout | None = None

    def __post_init__(self) -> None:
        if self.states.ndim != 4 or self.states.shape[-1] < 1:
            raise ValueError(f"states must have shape (M, k, λ, F), got {self.states.shape}")
        if self.layout is not None and self.states.shape[-1] != self.layout.size:
            raise ValueError(
                f"states hold {self.states.shape[-1]} values per step, {self.layout.describe()}"
            )
        if self.states.dtype != np.float32:
            raise ValueError(f"states must be float32, got {self.states.dtype}")
        m, k = self.states.shape[:2]
        for name in ("labels", "total_timesteps", "starts", "members"):
            shape = getattr(self, name).shape
            if shape != (m, k):
                raise ValueError(f"{name} must have shape {(m, k)}, got {shape}")

    def __len__(self) -> int:
        return int(self.states.shape[0])

    @property
    def tuple_size(self) -> int:
        """k, members per tuple."""
        return int(self.states.shape[1])

    @property
    def sub_len(self) -> int:
        """λ, states per member."""
        return int(self.states.shape[2])


def default_n_tuples(n_subtrajectories: int, tuple_size: int) -> int:
    """Section 4.2: number of tuples = sub-trajectories / tuple size, rounded up."""
    return math.ceil(n_subtrajectories / tuple_size)


def _distinct_rows(values: np.ndarray) -> np.ndarray:
    ordered = np.sort(values, axis=1)
    return np.all(np.diff(ordered, axis=1) != 0, axis=1)


def return_ranks(pool: SubTrajectories) -> np.ndarray:
    """(S,) int64: rank of each member's source trajectory by ground-truth return (0 the
    worst; equal returns share a rank), the quantity T-REX's labels order."""
    if pool.trajectory_return is None:
        raise ValueError("ranking by return needs the pool's trajectory returns")
    _, ranks = np.unique(pool.trajectory_return, return_inverse=True)
    return ranks.astype(np.int64).reshape(-1)


def noise_ranks(pool: SubTrajectories) -> np.ndarray:
    """(S,) int64: rank of each member's source trajectory by noise level, the *most*
    noise ranked 0 and less noise higher (equal levels share a rank): D-REX's preference
    of less noise, as a key the label functions order like a timestep."""
    if pool.noise is None:
        raise ValueError("ranking by noise needs the pool's noise levels (noise roll-outs)")
    _, ranks = np.unique(-pool.noise, return_inverse=True)
    return ranks.astype(np.int64).reshape(-1)


def ranking_keys(pool: SubTrajectories, approach: Approach) -> np.ndarray:
    """(S,) int64 key the approach's labels order: ``t_i + l_k``, the return's rank or
    the noise level's rank."""
    if approach.ranks_by == "return":
        return return_ranks(pool)
    if approach.ranks_by == "noise":
        return noise_ranks(pool)
    return pool.total_timestep


def sample_tuples(
    pool: SubTrajectories,
    approach: str | Approach,
    n_tuples: int,
    rng: np.random.Generator,
    max_rounds: int = 10_000,
) -> np.ndarray:
    """Draw ``n_tuples`` tuples of pool indices for ``approach`` (section 4.2, phases 1-3).

    Every member is uniform over the pool; tuples with repeated keys (total timesteps,
    or return or noise ranks for an approach ranking by them: so the members come from
    trajectories of different returns or noise levels) or rejected by the approach's acceptance test
    are redrawn (all rejected tuples of a
    round are redrawn together, in index order, which keeps the result a pure function
    of ``rng``).  Returns (n_tuples, k) int64.

    Raises:
        RuntimeError: if some tuples are still rejected after ``max_rounds`` rounds
            (e.g. the pool has fewer than k distinct total timesteps).
    """
    approach = get_approach(approach)
    k = approach.tuple_size
    size = len(pool)
    if n_tuples < 1:
        raise ValueError(f"n_tuples must be >= 1, got {n_tuples}")
    if size < 1:
        raise ValueError("the sub-trajectory pool is empty")
    totals = ranking_keys(pool, approach)
    members = rng.integers(0, size, size=(n_tuples, k), dtype=np.int64)
    pending = np.arange(n_tuples)
    for _ in range(max_rounds):
        drawn = members[pending]
        ok = _distinct_rows(totals[drawn])
        if ok.any():
            ok[ok] = approach.accepts(totals[drawn[ok]], pool.start[drawn[ok]])
        pending = pending[~ok]
        if pending.size == 0:
            return members
        members[pending] = rng.integers(0, size, size=(pending.size, k), dtype=np.int64)
    raise RuntimeError(
        f"{approach.name}: {pending.size} of {n_tuples} tuples still rejected after "
        f"{max_rounds} rounds; the pool cannot supply acceptable tuples"
    )


def dataset_from_pool(
    pool: SubTrajectories,
    approach: str | Approach,
    rng: np.random.Generator,
    n_tuples: int | None = None,
) -> PreferenceDataset:
    """Label tuples drawn from an existing pool of sub-trajectories (section 4.2).

    ``n_tuples`` defaults to ``ceil(len(pool) / k)`` (10,000 pairs / 6,667 triplets for
    the thesis' 20,000 sub-trajectories).
    """
    approach = get_approach(approach)
    if n_tuples is None:
        n_tuples = default_n_tuples(len(pool), approach.tuple_size)
    members = sample_tuples(pool, approach, n_tuples, rng)
    totals = pool.total_timestep[members]
    return PreferenceDataset(
        states=pool.states[members],
        labels=approach.labels(ranking_keys(pool, approach)[members]).astype(np.float32),
        total_timesteps=totals,
        starts=pool.start[members],
        members=members,
        approach=approach.name,
        layout=pool.layout,
    )


def build_dataset(
    train_trajectories: Sequence[Trajectory],
    approach: str | Approach,
    n_sub: int = N_SUB,
    sub_len: int = SUB_LEN,
    rng: np.random.Generator | None = None,
    n_tuples: int | None = None,
    inputs: str = "observation",
) -> PreferenceDataset:
    """Sections 4.1-4.2 end to end: sample sub-trajectories, draw and label tuples.

    Pure: the result depends only on the trajectories, the parameters and ``rng``.
    The sub-trajectory pool is drawn first from ``rng``, so generators with the same
    seed give every approach the same 20,000 sub-trajectories; the approaches then
    differ only in their tuples and labels. Each step holds the net's ``inputs``
    (``reward_net.inputs``); every kind draws the same tuples from the same ``rng``.
    """
    if rng is None:
        raise ValueError("pass an explicit numpy.random.Generator for reproducibility")
    pool = sample_subtrajectories(
        train_trajectories, n_sub=n_sub, sub_len=sub_len, rng=rng, inputs=inputs
    )
    return dataset_from_pool(pool, approach, rng, n_tuples=n_tuples)


def check_names(approaches: Sequence[str], loss: str, section: str = "reward_net") -> None:
    """ValueError naming the key unless every approach and the loss are registered and the
    loss fits every approach: its tuple size (Bradley-Terry takes pairs only) and, for a
    loss that reads the labels as an order (Plackett-Luce), labels that give one.
    ``section`` is the params section that names them (``extension_listwise``, too)."""
    from snake_trex.preference.losses import LOSSES

    unknown = [a for a in approaches if a not in APPROACHES]
    if unknown:
        raise ValueError(
            f"{section}.approaches: unknown approach(es) {unknown}; known: {sorted(APPROACHES)}"
        )
    if loss not in LOSSES:
        raise ValueError(f"{section}.loss: unknown loss {loss!r}; known: {sorted(LOSSES)}")
    chosen = LOSSES[loss]
    for name in approaches:
        approach = APPROACHES[name]
        k = approach.tuple_size
        if chosen.tuple_sizes is not None and k not in chosen.tuple_sizes:
            raise ValueError(
                f"{section}.loss: {loss!r} takes tuples of {sorted(chosen.tuple_sizes)} "
                f"members only; {section}.approaches has {name!r} with {k}"
            )
        if chosen.needs_order and not approach.orders:
            raise ValueError(
                f"{section}.loss: {loss!r} needs labels that order each tuple's members; "
                f"{section}.approaches has {name!r}, whose labels give no order"
            )


def check_param_names(params) -> None:  # type: ignore[no-untyped-def]
    """:func:`check_names` of ``reward_net`` and, where the file has it, of
    ``extension_listwise`` (``params``: a :class:`snake_trex.config.Params`)."""
    check_names(params.reward_net.approaches, params.reward_net.loss)
    ext = params.extension_listwise
    if ext is not None:
        check_names(ext.approaches, ext.loss, section="extension_listwise")
