"""Labels (eqs. 4.1a, 4.2a), the monotonicity check and the approach registry (4.2)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from snake_trex.preference.approaches import (
    APPROACHES,
    Approach,
    build_dataset,
    check_names,
    dataset_from_pool,
    default_n_tuples,
    get_approach,
    register_approach,
    return_ranks,
    sample_tuples,
)
from snake_trex.preference.labels import (
    TRIPLET_TIE_LABEL,
    label_pair,
    label_pairs,
    label_ranks,
    label_triplet,
    label_triplets,
    monotonic,
    orders_agree,
    pair_label,
    triplet_label,
)
from snake_trex.preference.subtrajectories import SubTrajectories, sample_subtrajectories
from snake_trex.preference.trajectories import Trajectory
from snake_trex.testing.strategies import (
    distinct_timesteps,
    equidistant_triplets,
    timestep_tuples,
    tuple_provenance,
)
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories


def orders_disagree(totals: list[int] | np.ndarray, starts: list[int] | np.ndarray) -> bool:
    """Is there a member with a higher total timestep but an earlier start than another?"""
    return any(
        totals[a] > totals[b] and starts[a] < starts[b]
        for a, b in itertools.permutations(range(len(totals)), 2)
    )


# ------------------------------------------------------------------ label functions


@given(distinct_timesteps(2))
def test_pair_labels_are_one_hot_on_the_later_timestep(ts: list[int]) -> None:
    labels = label_pair(ts)
    assert labels.dtype == np.float32
    assert sorted(labels.tolist()) == [0.0, 1.0]
    assert labels[int(np.argmax(ts))] == 1.0


@given(distinct_timesteps(3))
def test_triplet_labels_max_min_and_middle_distance_rule(ts: list[int]) -> None:
    labels = label_triplet(ts)
    hi, lo = int(np.argmax(ts)), int(np.argmin(ts))
    mid = 3 - hi - lo
    assert labels[hi] == 1.0
    assert labels[lo] == 0.0
    to_hi, to_lo = abs(ts[mid] - ts[hi]), abs(ts[mid] - ts[lo])
    expected = 1.0 if to_hi < to_lo else 0.0 if to_hi > to_lo else TRIPLET_TIE_LABEL
    assert labels[mid] == expected


@given(equidistant_triplets())
def test_triplet_tie_rule_gives_the_equidistant_middle_one_half(ts: list[int]) -> None:
    labels = label_triplet(ts)
    mid = int(np.argsort(ts)[1])
    assert TRIPLET_TIE_LABEL == 0.5
    assert labels[mid] == 0.5
    assert sorted(labels.tolist()) == [0.0, 0.5, 1.0]


def test_triplet_examples() -> None:
    assert label_triplet([0, 9, 10]).tolist() == [0.0, 1.0, 1.0]
    assert label_triplet([0, 1, 10]).tolist() == [0.0, 0.0, 1.0]
    assert label_triplet([10, 5, 0]).tolist() == [1.0, 0.5, 0.0]
    # Repeats (only possible when labelling by starts): max clause first.
    assert label_triplet([3, 3, 3]).tolist() == [1.0, 1.0, 1.0]
    assert label_triplet([3, 3, 1]).tolist() == [1.0, 1.0, 0.0]
    assert label_triplet([3, 1, 1]).tolist() == [1.0, 0.0, 0.0]
    assert label_pair([4, 4]).tolist() == [1.0, 1.0]


@pytest.mark.parametrize("k", [2, 3])
@given(data=st.data())
def test_labels_never_decrease_with_timestep(k: int, data: st.DataObject) -> None:
    ts = np.array(data.draw(timestep_tuples(k, 50)))
    labels = label_pair(ts) if k == 2 else label_triplet(ts)
    order = np.argsort(ts, kind="stable")
    assert np.all(np.diff(labels[order]) >= 0)
    # Equal timesteps get equal labels.
    for a, b in itertools.combinations(range(k), 2):
        if ts[a] == ts[b]:
            assert labels[a] == labels[b]


@pytest.mark.parametrize("k", [2, 3])
@given(data=st.data())
def test_vectorised_labels_match_the_equations_written_out(k: int, data: st.DataObject) -> None:
    ts = data.draw(timestep_tuples(k, 30))
    element = pair_label if k == 2 else triplet_label
    vector = label_pair(ts) if k == 2 else label_triplet(ts)
    assert vector.tolist() == [element(w, ts) for w in ts]


@pytest.mark.parametrize("k", [2, 3, 5])
@given(data=st.data())
def test_rank_labels_are_the_order_of_the_keys(k: int, data: st.DataObject) -> None:
    ts = np.array([data.draw(distinct_timesteps(k)), data.draw(timestep_tuples(k, 3))])
    labels = label_ranks(ts)
    assert labels.dtype == np.float32
    # distinct keys: ranks 0, 1/(k-1), ..., 1 in the keys' order
    assert np.array_equal(labels[0], np.argsort(np.argsort(ts[0])) / (k - 1))
    if k == 2:
        assert np.array_equal(labels[0], label_pairs(ts[:1])[0])  # eq. 4.1a for pairs
    # repeats: equal keys equal labels, never decreasing with the key
    order = np.argsort(ts[1], kind="stable")
    assert np.all(np.diff(labels[1][order]) >= 0)
    for a, b in itertools.combinations(range(k), 2):
        assert (labels[1, a] == labels[1, b]) == (ts[1, a] == ts[1, b])


def test_label_functions_validate_shapes() -> None:
    with pytest.raises(ValueError, match=r"\(M, 2\)"):
        label_pairs(np.zeros((4, 3), dtype=int))
    with pytest.raises(ValueError, match=r"\(M, 3\)"):
        label_triplet([1, 2])
    with pytest.raises(ValueError, match="integer"):
        label_pairs(np.array([[0.5, 1.0]]))
    with pytest.raises(ValueError, match=r"\(M, k >= 2\)"):
        label_ranks(np.zeros((4, 1), dtype=int))


# ------------------------------------------------------------------ monotonicity check


@pytest.mark.parametrize("name", ["pair", "triplet"])
@given(data=st.data())
def test_checked_approaches_never_admit_disagreeing_orders(name: str, data: st.DataObject) -> None:
    approach = get_approach(name)
    totals, starts = data.draw(tuple_provenance(approach.tuple_size))
    accepted = bool(approach.accepts(np.array([totals]), np.array([starts]))[0])
    if orders_disagree(totals, starts):
        assert not accepted
    if len(set(starts)) < len(starts):
        assert not accepted  # equal starts are rejected
    if accepted:
        assert (
            approach.labels(np.array([totals])).tolist()
            == approach.labels(np.array([starts])).tolist()
        )


@given(tuple_provenance(3))
def test_naive_triplet_admits_every_tuple(provenance: tuple[list[int], list[int]]) -> None:
    totals, starts = provenance
    assert bool(get_approach("naive_triplet").accepts(np.array([totals]), np.array([starts]))[0])


def test_monotonicity_examples() -> None:
    # Later checkpoint, later start: accepted.  Later checkpoint, earlier start: rejected.
    assert monotonic(label_pairs, [[5000 + 100, 10]], [[100, 10]]).tolist() == [True]
    assert monotonic(label_pairs, [[5000 + 10, 900]], [[10, 900]]).tolist() == [False]
    # Equal starts label [1, 1] by start: rejected.
    assert monotonic(label_pairs, [[5000 + 7, 7]], [[7, 7]]).tolist() == [False]
    # Same order by both, but the middle member's distance rule differs: rejected.
    totals = [[0, 5000 + 800, 15000 + 900]]
    starts = [[0, 800, 900]]
    assert label_triplets(totals).tolist() == [[0.0, 0.0, 1.0]]
    assert label_triplets(starts).tolist() == [[0.0, 1.0, 1.0]]
    assert orders_agree(totals, starts).tolist() == [True]
    assert monotonic(label_triplets, totals, starts).tolist() == [False]
    # Labels agree ([0, 0, 1] both ways) but the two 0 members are in opposite orders:
    # rejected by the order condition.
    totals = [[0 + 400, 5000 + 100, 10000 + 900]]
    starts = [[400, 100, 900]]
    assert label_triplets(totals).tolist() == label_triplets(starts).tolist() == [[0, 0, 1]]
    assert orders_agree(totals, starts).tolist() == [False]
    assert monotonic(label_triplets, totals, starts).tolist() == [False]


def _pool(rng: np.random.Generator, n_traj: int = 8, length: int = 60) -> SubTrajectories:
    trajs = make_trajectories(SyntheticConfig(n_trajectories=n_traj, length=length), rng)
    return sample_subtrajectories(trajs, n_sub=20, sub_len=5, rng=rng)


def test_dataset_pipeline_respects_the_check_and_naive_does_not() -> None:
    rng = np.random.default_rng(3)
    pool = _pool(rng)
    for name in ("pair", "triplet"):
        ds = dataset_from_pool(pool, name, np.random.default_rng(4))
        assert not any(
            orders_disagree(t, s) for t, s in zip(ds.total_timesteps, ds.starts, strict=True)
        )
    naive = dataset_from_pool(pool, "naive_triplet", np.random.default_rng(4))
    n_disagree = sum(
        orders_disagree(t, s) for t, s in zip(naive.total_timesteps, naive.starts, strict=True)
    )
    # Half of the start orders are reversed relative to the checkpoints: most naive
    # triplets disagree somewhere.
    assert n_disagree > len(naive) // 4


# ------------------------------------------------------------------ tuple sampling


def test_thesis_dataset_sizes() -> None:
    assert default_n_tuples(20_000, 2) == 10_000
    assert default_n_tuples(20_000, 3) == 6_667
    rng = np.random.default_rng(0)
    # A thesis-shaped pool (200 checkpoints 5000 steps apart, 100 starts each from
    # U[0, 949]) with placeholder one-step states: only the bookkeeping matters here.
    checkpoints = np.repeat(np.arange(200) * 5000, 100)
    starts = rng.integers(0, 950, size=20_000)
    pool = SubTrajectories(
        states=np.zeros((20_000, 1, 27), np.float32),
        trajectory_index=np.repeat(np.arange(200), 100),
        checkpoint_timestep=checkpoints,
        start=starts,
    )
    for name, expected in (("pair", 10_000), ("triplet", 6_667), ("naive_triplet", 6_667)):
        ds = dataset_from_pool(pool, name, np.random.default_rng(1))
        assert len(ds) == expected
        assert ds.labels.shape == (expected, get_approach(name).tuple_size)


def test_build_dataset_end_to_end_at_paper_scale() -> None:
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=200, length=1000), np.random.default_rng(0)
    )
    ds = build_dataset(trajs, "pair", rng=np.random.default_rng(1))
    assert ds.states.shape == (10_000, 2, 50, 27)
    assert ds.states.dtype == np.float32
    assert ds.labels.dtype == np.float32
    assert ds.total_timesteps.dtype == np.int64
    assert np.all(ds.labels.sum(axis=1) == 1)


def test_dataset_contents_are_consistent_and_reproducible() -> None:
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=10, length=80), np.random.default_rng(5)
    )
    a = build_dataset(trajs, "triplet", n_sub=10, sub_len=7, rng=np.random.default_rng(9))
    b = build_dataset(trajs, "triplet", n_sub=10, sub_len=7, rng=np.random.default_rng(9))
    for field in ("states", "labels", "total_timesteps", "starts", "members"):
        assert np.array_equal(getattr(a, field), getattr(b, field))
    assert len(a) == default_n_tuples(100, 3) == 34
    by_step = {t.timestep: t for t in trajs}
    for m in range(len(a)):
        assert len(set(a.total_timesteps[m].tolist())) == 3
        for j in range(3):
            start = int(a.starts[m, j])
            checkpoint = int(a.total_timesteps[m, j]) - start
            expected = by_step[checkpoint].states[start : start + 7]
            assert np.array_equal(a.states[m, j], expected)
    assert np.array_equal(a.labels, label_triplets(a.total_timesteps))
    c = build_dataset(trajs, "triplet", n_sub=10, sub_len=7, rng=np.random.default_rng(10))
    assert not np.array_equal(a.members, c.members)


def test_sample_tuples_reports_an_impossible_pool() -> None:
    pool = SubTrajectories(
        states=np.zeros((4, 1, 27), np.float32),
        trajectory_index=np.zeros(4, np.int64),
        checkpoint_timestep=np.zeros(4, np.int64),
        start=np.array([1, 1, 2, 2]),
    )
    with pytest.raises(RuntimeError, match="still rejected"):
        sample_tuples(pool, "triplet", 3, np.random.default_rng(0), max_rounds=50)


# ------------------------------------------------------------------ registry


def test_registry_has_the_three_thesis_approaches() -> None:
    assert {"pair", "triplet", "naive_triplet"} <= set(APPROACHES)
    assert get_approach("pair").tuple_size == 2
    assert get_approach("triplet").accept is not None
    assert get_approach("naive_triplet").accept is None


def test_trex_triplets_order_three_trajectories_by_return() -> None:
    returns = [5.0, -3.0, 12.0, 0.5, 7.0]  # not in checkpoint order: the labels must not care
    rng = np.random.default_rng(0)
    trajs = [
        Trajectory(rng.standard_normal((30, 4)), np.zeros(30), np.full(30, r / 30), None, 1000 * i)
        for i, r in enumerate(returns)
    ]
    pool = sample_subtrajectories(trajs, n_sub=20, sub_len=10, rng=np.random.default_rng(1))
    data = dataset_from_pool(pool, "trex_triplet", np.random.default_rng(2), n_tuples=300)
    source = pool.trajectory_index[data.members]
    assert np.all(np.sort(source, axis=1)[:, 1:] != np.sort(source, axis=1)[:, :-1])
    member_returns = np.asarray(returns)[source]
    assert np.array_equal(data.labels, np.argsort(np.argsort(member_returns, axis=1), axis=1) / 2)
    assert np.array_equal(data.labels, label_ranks(return_ranks(pool)[data.members]))
    assert sorted(data.labels[0].tolist()) == [0.0, 0.5, 1.0]
    approach = get_approach("trex_triplet")
    assert approach.ranks_by == "return" and approach.accept is None and approach.orders
    assert approach.tuple_size == 3


def test_check_names_refuses_a_loss_that_does_not_fit_an_approach(indifferent_approach) -> None:  # type: ignore[no-untyped-def]
    check_names(["pair", "triplet", "naive_triplet", "trex_pair", "trex_triplet"], "plackett_luce")
    check_names(["pair", "trex_triplet"], "thesis_bce")
    with pytest.raises(
        ValueError, match=r"^reward_net.loss: 'bradley_terry' takes tuples of \[2\]"
    ):
        check_names(["pair", "triplet"], "bradley_terry")
    with pytest.raises(ValueError, match=r"^reward_net.approaches: unknown approach\(es\) \['q'\]"):
        check_names(["pair", "q"], "thesis_bce")
    check_names([indifferent_approach.name], "thesis_bce")
    with pytest.raises(ValueError, match=r"^reward_net.loss: 'plackett_luce' needs labels"):
        check_names(["pair", indifferent_approach.name], "plackett_luce")


def test_unknown_approach_names_the_known_ones() -> None:
    with pytest.raises(ValueError, match=r"unknown approach 'quad'.*naive_triplet.*pair.*triplet"):
        get_approach("quad")


def test_register_approach_extends_without_touching_others() -> None:
    extra = Approach(name="test_only_pair", tuple_size=2, label_fn=label_pairs)
    try:
        register_approach(extra)
        assert get_approach("test_only_pair") is extra
        with pytest.raises(ValueError, match="already registered"):
            register_approach(extra)
        pool = _pool(np.random.default_rng(0))
        ds = dataset_from_pool(pool, "test_only_pair", np.random.default_rng(1), n_tuples=5)
        assert ds.approach == "test_only_pair" and len(ds) == 5
    finally:
        APPROACHES.pop("test_only_pair", None)


def test_same_seed_gives_every_approach_the_same_pool() -> None:
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=6, length=100), np.random.default_rng(2)
    )
    datasets = [
        build_dataset(trajs, name, n_sub=10, sub_len=8, rng=np.random.default_rng(5))
        for name in ("pair", "triplet", "naive_triplet")
    ]
    start_of: dict[int, int] = {}
    for ds in datasets:
        for index, start in zip(ds.members.ravel(), ds.starts.ravel(), strict=True):
            assert start_of.setdefault(int(index), int(start)) == int(start)
