"""Preference tuples from D-REX's automatically ranked demonstrations (beyond the thesis).

D-REX (Brown, Goo and Niekum, CoRL 2019) labels sub-trajectories of noise roll-outs of
one policy (:mod:`snake_trex.rl.noise_rollout`) by their noise level: the one rolled
out with less ε-greedy noise is preferred. Its MuJoCo code draws a pair of snippets
from trajectories of two noise levels at least ``min_noise_margin`` = 0.3 apart
(``drex.py``; snippets of 50 steps, 5,000 pairs).

Here the tuples are built as the thesis' (section 4.2), with the noise in place of the
timestep:

* sub-trajectories: :func:`sample_subtrajectories` on the noise trajectories, ``n_sub``
  of ``sub_len`` steps from each (``data.n_sub``, ``data.sub_len``), all of them (no
  train / test split: the noise roll-outs are not the evaluation's demonstrations);
* tuples: k = the approach's tuple size, drawn by :func:`sample_tuples` with the
  approach :func:`by_noise` derives: members from k *different* noise levels whose ε
  differ pairwise by at least ``reward_net.noise_margin`` (0: any different levels),
  and **no** monotonicity check (phase 3 compares timesteps, which a noise roll-out's
  index is not); so ``triplet`` and ``naive_triplet`` draw and label alike here;
* labels: the approach's own label function on the noise rank
  (:func:`snake_trex.preference.approaches.noise_ranks`: the most noise 0, less noise
  higher), so a pair's label is 1 on the less noisy member (eq. 4.1a's form, D-REX's
  label) and a triplet's is eq. 4.2a on the ranks (1 least noise, 0 most, the middle
  member by its distance in ranks, which for evenly spaced levels is the distance in ε);
* count: ``ceil(S / k)`` for S noise sub-trajectories, the thesis' rule (100 roll-outs x
  100 sub-trajectories give 5,000 pairs, D-REX's number).

``reward_net.demonstrations`` chooses the training tuples of ``repro train-reward``
(:func:`reward_dataset`): ``checkpoints`` the thesis' tuples only, ``noise`` these only,
``mixed`` the union of both families, each built by its own rule and count
(``ceil(S_checkpoints / k) + ceil(S_noise / k)`` tuples) and none with members of both.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Literal

import numpy as np

from snake_trex.preference.approaches import (
    Approach,
    PreferenceDataset,
    build_dataset,
    dataset_from_pool,
    get_approach,
)
from snake_trex.preference.subtrajectories import (
    N_SUB,
    SUB_LEN,
    SubTrajectories,
    sample_subtrajectories,
)
from snake_trex.preference.trajectories import Trajectory

Demonstrations = Literal["checkpoints", "noise", "mixed"]
DEMONSTRATIONS: tuple[Demonstrations, ...] = ("checkpoints", "noise", "mixed")
"""Values of ``reward_net.demonstrations``: the thesis', D-REX's and their union."""

MARGIN_TOLERANCE = 1e-9
"""Slack of the margin test, so that levels written as decimals (0.35 - 0.05 is
0.29999999999999993 in floating point) are 0.3 apart as written."""


def _separated(levels: np.ndarray, margin: float) -> np.ndarray:
    """(M,) bool: the (M, k) noise levels of each tuple differ pairwise by >= margin."""
    gaps = np.diff(np.sort(levels, axis=1), axis=1)
    return np.all(gaps >= margin - MARGIN_TOLERANCE, axis=1)


def max_separated_levels(levels: Sequence[float], margin: float) -> int:
    """Most distinct levels that differ pairwise by >= ``margin`` (greedy from the lowest,
    which is optimal on a line): the largest tuple the levels can label."""
    ordered = np.unique(np.asarray(levels, dtype=np.float64))
    if ordered.size == 0:
        return 0
    count, last = 1, ordered[0]
    for level in ordered[1:]:
        if level - last >= margin - MARGIN_TOLERANCE:
            count, last = count + 1, level
    return count


def noise_levels(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """(N,) float64 noise levels; ValueError if a trajectory has none (a checkpoint's)."""
    missing = sum(t.noise is None for t in trajectories)
    if missing:
        raise ValueError(
            f"{missing} of {len(trajectories)} trajectories have no noise level "
            "(checkpoint demonstrations, not the noise roll-outs of repro rollout-noise)"
        )
    return np.array([t.noise for t in trajectories], dtype=np.float64)


def check_noise_trajectories(
    trajectories: Sequence[Trajectory], tuple_size: int, margin: float
) -> None:
    """ValueError unless every trajectory has a noise level and the levels hold
    ``tuple_size`` members that differ pairwise by at least ``margin``."""
    levels = noise_levels(trajectories)
    found = max_separated_levels(levels, margin)
    if found < tuple_size:
        raise ValueError(
            f"noise levels {sorted(set(levels.tolist()))} hold {found} level(s) "
            f"{margin} apart (reward_net.noise_margin), a tuple needs {tuple_size}"
        )


def by_noise(approach: str | Approach, pool: SubTrajectories, margin: float) -> Approach:
    """``approach`` ranking by noise (D-REX): its k and label function, keys the noise
    ranks, tuples accepted when their members' ε differ pairwise by >= ``margin`` (and,
    as every tuple, have distinct ranks); no monotonicity check."""
    approach = get_approach(approach)
    if pool.noise is None:
        raise ValueError("ranking by noise needs the pool's noise levels (noise roll-outs)")
    if not 0.0 <= margin < 1.0:
        raise ValueError(f"noise margin must be in [0, 1), got {margin}")
    # noise_ranks' key r belongs to the r-th largest level: level = -unique(-noise)[r]
    level_of_rank = -np.unique(-pool.noise)

    def accept(keys: np.ndarray, starts: np.ndarray) -> np.ndarray:
        return _separated(level_of_rank[keys], margin)

    return replace(
        approach,
        accept=accept,
        ranks_by="noise",
        description=f"{approach.description}; D-REX: ranked by noise (less is better)",
    )


def noise_dataset(
    trajectories: Sequence[Trajectory],
    approach: str | Approach,
    margin: float,
    rng: np.random.Generator,
    n_sub: int = N_SUB,
    sub_len: int = SUB_LEN,
    n_tuples: int | None = None,
    inputs: str = "observation",
) -> PreferenceDataset:
    """D-REX's tuples of the noise roll-outs (module docstring): sub-trajectories drawn
    first from ``rng``, then ``n_tuples`` (default ``ceil(S / k)``) tuples labelled by
    noise, each step holding the net's ``inputs``. Pure: a function of the inputs and
    ``rng``."""
    approach = get_approach(approach)
    check_noise_trajectories(trajectories, approach.tuple_size, margin)
    pool = sample_subtrajectories(
        trajectories, n_sub=n_sub, sub_len=sub_len, rng=rng, inputs=inputs
    )
    return dataset_from_pool(pool, by_noise(approach, pool, margin), rng, n_tuples=n_tuples)


def concatenate(
    first: PreferenceDataset, second: PreferenceDataset, first_pool_size: int
) -> PreferenceDataset:
    """The tuples of ``first`` then of ``second``; ``second``'s members are offset by
    ``first_pool_size``, so that the members index ``first``'s pool followed by
    ``second``'s."""
    if first.states.shape[1:] != second.states.shape[1:]:
        raise ValueError(
            f"tuples of shape {first.states.shape[1:]} and {second.states.shape[1:]} "
            "cannot be trained on together"
        )
    if first.layout is not None and second.layout is not None and first.layout != second.layout:
        raise ValueError(
            f"tuples of {first.layout.describe()} and of {second.layout.describe()} cannot be "
            "trained on together"
        )
    if len(first) and first_pool_size <= int(first.members.max()):
        raise ValueError(f"first_pool_size {first_pool_size} is smaller than first's pool")
    offset = first_pool_size
    return PreferenceDataset(
        states=np.concatenate([first.states, second.states]),
        labels=np.concatenate([first.labels, second.labels]),
        total_timesteps=np.concatenate([first.total_timesteps, second.total_timesteps]),
        starts=np.concatenate([first.starts, second.starts]),
        members=np.concatenate([first.members, second.members + offset]),
        approach=first.approach,
        layout=first.layout if first.layout is not None else second.layout,
    )


def reward_dataset(
    demonstrations: Demonstrations,
    approach: str | Approach,
    rng: np.random.Generator,
    train: Sequence[Trajectory] = (),
    noise: Sequence[Trajectory] = (),
    margin: float = 0.0,
    n_sub: int = N_SUB,
    sub_len: int = SUB_LEN,
    inputs: str = "observation",
) -> tuple[PreferenceDataset, dict[str, int]]:
    """The training tuples of ``reward_net.demonstrations`` and their count per family.

    ``checkpoints``: :func:`build_dataset` on the training demonstrations ``train``, the
    thesis' tuples (the same bytes as before D-REX existed). ``noise``:
    :func:`noise_dataset` on ``noise``. ``mixed``: the thesis' tuples, drawn first from
    ``rng`` exactly as ``checkpoints`` draws them, then the noise tuples from the same
    generator, concatenated (:func:`concatenate`; the noise tuples' members index the
    noise pool after the ``len(train) * n_sub`` checkpoint sub-trajectories). Every
    step holds the net's ``inputs`` (``reward_net.inputs``).
    """
    if demonstrations not in DEMONSTRATIONS:
        raise ValueError(f"demonstrations: {demonstrations!r} is not one of {DEMONSTRATIONS}")
    parts: dict[str, PreferenceDataset] = {}
    if demonstrations in ("checkpoints", "mixed"):
        parts["checkpoints"] = build_dataset(
            train, approach, n_sub=n_sub, sub_len=sub_len, rng=rng, inputs=inputs
        )
    if demonstrations in ("noise", "mixed"):
        parts["noise"] = noise_dataset(
            noise, approach, margin, rng, n_sub=n_sub, sub_len=sub_len, inputs=inputs
        )
    counts = {name: len(part) for name, part in parts.items()}
    if demonstrations == "mixed":
        return concatenate(parts["checkpoints"], parts["noise"], len(train) * n_sub), counts
    return parts[demonstrations], counts


def net_tuples(  # type: ignore[no-untyped-def]
    params,
    approach: str,
    seed: int,
    train: Sequence[Trajectory] = (),
    noise: Sequence[Trajectory] = (),
) -> tuple[PreferenceDataset, dict[str, int]]:
    """The training tuples of reward net ``seed`` and their count per family:
    :func:`reward_dataset` of ``params.reward_net.demonstrations`` (``params``: a
    :class:`snake_trex.config.Params`). What train-reward fits, and the offline pool the
    relabelling rounds extend. One generator per seed, so the same seed draws the same
    sub-trajectory pool for every approach (its first draws) and approaches differ only
    in tuples and labels; with ``mixed`` the noise tuples come after the thesis' (which
    stay the same). Each step holds ``reward_net.inputs``."""
    return reward_dataset(
        params.reward_net.demonstrations,
        approach,
        np.random.default_rng(seed),
        train=train,
        noise=noise,
        margin=params.reward_net.noise_margin,
        n_sub=params.data.n_sub,
        sub_len=params.data.sub_len,
        inputs=params.reward_net.inputs,
    )


__all__ = [
    "DEMONSTRATIONS",
    "by_noise",
    "check_noise_trajectories",
    "concatenate",
    "max_separated_levels",
    "net_tuples",
    "noise_dataset",
    "noise_levels",
    "reward_dataset",
]
