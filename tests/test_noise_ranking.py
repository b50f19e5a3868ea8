"""D-REX's labels by noise level (beyond the thesis): tuples, labels, counts, mixed sets."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from snake_trex.evaluation.metrics import spearman
from snake_trex.preference.approaches import (
    build_dataset,
    dataset_from_pool,
    default_n_tuples,
    get_approach,
    noise_ranks,
)
from snake_trex.preference.labels import label_pairs, label_triplets
from snake_trex.preference.noise_ranking import (
    by_noise,
    check_noise_trajectories,
    concatenate,
    max_separated_levels,
    noise_dataset,
    reward_dataset,
)
from snake_trex.preference.prefnet import predict_returns
from snake_trex.preference.subtrajectories import sample_subtrajectories
from snake_trex.preference.training import train_prefnet
from snake_trex.preference.trajectories import Trajectory, cumulative_rewards
from snake_trex.testing.params import train_config
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories, make_trajectory

LEVELS = (0.0, 0.25, 0.5, 0.75, 1.0)


def _noise_trajectories(
    levels: tuple[float, ...] = LEVELS, per_level: int = 2, length: int = 60, seed: int = 0
) -> list[Trajectory]:
    """Synthetic noise roll-outs: quality falls as ε rises; timestep = running index."""
    config = SyntheticConfig(length=length, warmup=5)
    rng = np.random.default_rng(seed)
    out = []
    for li, eps in enumerate(levels):
        for e in range(per_level):
            traj = make_trajectory(1.5 * (1.0 - eps), li * per_level + e, config, rng)
            out.append(dataclasses.replace(traj, noise=eps))
    return out


def test_noise_ranks_put_less_noise_higher() -> None:
    trajs = _noise_trajectories(levels=(0.5, 0.0, 0.9), per_level=1)
    pool = sample_subtrajectories(trajs, n_sub=3, sub_len=10, rng=np.random.default_rng(0))
    assert noise_ranks(pool).tolist() == [1, 1, 1, 2, 2, 2, 0, 0, 0]
    plain = sample_subtrajectories(
        make_trajectories(SyntheticConfig(n_trajectories=2, length=30), np.random.default_rng(0)),
        n_sub=2,
        sub_len=10,
        rng=np.random.default_rng(0),
    )
    assert plain.noise is None
    with pytest.raises(ValueError, match="noise levels"):
        noise_ranks(plain)
    with pytest.raises(ValueError, match="noise levels"):
        by_noise("pair", plain, 0.0)


@pytest.mark.parametrize("approach", ["pair", "triplet", "naive_triplet", "trex_pair"])
def test_noise_tuples_come_from_separated_levels_and_prefer_less_noise(approach: str) -> None:
    trajs = _noise_trajectories()
    k = get_approach(approach).tuple_size
    margin = 0.25 if k == 2 else 0.5 - 1e-12  # three levels 0.5 apart: 0, 0.5, 1
    data = noise_dataset(trajs, approach, margin, np.random.default_rng(3), n_sub=20, sub_len=10)
    assert len(data) == default_n_tuples(len(trajs) * 20, k)  # ceil(S / k), the thesis' rule
    pool = sample_subtrajectories(trajs, n_sub=20, sub_len=10, rng=np.random.default_rng(3))
    eps = pool.noise[data.members]  # the same pool: its draws come first
    assert np.array_equal(pool.states[data.members], data.states)
    gaps = np.diff(np.sort(eps, axis=1), axis=1)
    assert np.all(gaps >= margin - 1e-9)  # different levels, at least the margin apart
    label_fn = label_pairs if k == 2 else label_triplets
    ranks = len(LEVELS) - 1 - np.searchsorted(LEVELS, eps)  # the most noise 0
    assert np.array_equal(data.labels, label_fn(ranks))
    best = eps.argmin(axis=1)
    assert np.all(data.labels[np.arange(len(data)), best] == 1.0)  # the least noise wins
    assert np.all(data.labels[np.arange(len(data)), eps.argmax(axis=1)] == 0.0)
    # no monotonicity check: the preferred member starts later in some tuples, earlier in others
    later = data.starts[np.arange(len(data)), best] > data.starts.min(axis=1)
    assert later.any() and (~later).any()


def test_noise_triplets_label_the_middle_member_by_its_distance() -> None:
    trajs = _noise_trajectories()  # evenly spaced levels: rank distance = ε distance
    data = noise_dataset(trajs, "triplet", 0.0, np.random.default_rng(0), n_sub=10, sub_len=10)
    eps = sample_subtrajectories(trajs, 10, 10, np.random.default_rng(0)).noise[data.members]
    rows = np.arange(len(data))
    order = np.argsort(eps, axis=1)  # least noise, middle, most noise
    low, mid, high = (eps[rows, order[:, i]] for i in range(3))
    middle = data.labels[rows, order[:, 1]]
    to_best, to_worst = mid - low, high - mid
    assert np.all(middle[to_best < to_worst - 1e-9] == 1.0)
    assert np.all(middle[to_best > to_worst + 1e-9] == 0.0)
    tie = np.isclose(to_best, to_worst)
    assert np.all(middle[tie] == 0.5) and tie.any() and (to_best < to_worst - 1e-9).any()


def test_noise_datasets_are_pure_functions_of_the_generator() -> None:
    trajs = _noise_trajectories()
    a = noise_dataset(trajs, "pair", 0.3, np.random.default_rng(7), n_sub=10, sub_len=10)
    b = noise_dataset(trajs, "pair", 0.3, np.random.default_rng(7), n_sub=10, sub_len=10)
    c = noise_dataset(trajs, "pair", 0.3, np.random.default_rng(8), n_sub=10, sub_len=10)
    for field in ("states", "labels", "starts", "members"):
        assert getattr(a, field).tobytes() == getattr(b, field).tobytes()
    assert not np.array_equal(a.members, c.members)


def test_the_margin_counts_levels_as_written() -> None:
    levels = [round(0.05 * i, 2) for i in range(20)]  # D-REX's 0.0, 0.05, ..., 0.95
    assert max_separated_levels(levels, 0.3) == 4  # 0, 0.3, 0.6, 0.9
    assert max_separated_levels([0.05, 0.35], 0.3) == 2  # 0.35 - 0.05 < 0.3 in floats
    assert max_separated_levels(levels, 0.0) == 20
    assert max_separated_levels([0.2, 0.2, 0.2], 0.0) == 1
    pool = sample_subtrajectories(
        _noise_trajectories(levels=(0.05, 0.35), per_level=1), 5, 10, np.random.default_rng(0)
    )
    data = dataset_from_pool(pool, by_noise("pair", pool, 0.3), np.random.default_rng(0), 5)
    assert len(data) == 5


def test_unusable_noise_demonstrations_are_refused() -> None:
    checkpoints = make_trajectories(
        SyntheticConfig(n_trajectories=3, length=30), np.random.default_rng(0)
    )
    with pytest.raises(ValueError, match="3 of 3 trajectories have no noise level"):
        check_noise_trajectories(checkpoints, 2, 0.0)
    with pytest.raises(ValueError, match=r"hold 1 level\(s\) 0.3 apart.*needs 2"):
        check_noise_trajectories(_noise_trajectories(levels=(0.0, 0.1, 0.2)), 2, 0.3)
    with pytest.raises(ValueError, match=r"hold 2 level\(s\).*needs 3"):
        check_noise_trajectories(_noise_trajectories(levels=(0.0, 1.0)), 3, 0.0)
    check_noise_trajectories(_noise_trajectories(levels=(0.0, 0.5, 1.0)), 3, 0.5)
    mixed = [*_noise_trajectories(per_level=1)[:2], checkpoints[0]]
    with pytest.raises(ValueError, match="noise level"):
        sample_subtrajectories(mixed, 2, 10, np.random.default_rng(0))


def test_reward_dataset_of_each_demonstrations_setting() -> None:
    train = make_trajectories(
        SyntheticConfig(n_trajectories=8, length=60), np.random.default_rng(1)
    )
    noise = _noise_trajectories()
    kw = {"margin": 0.3, "n_sub": 10, "sub_len": 10}
    thesis = build_dataset(train, "pair", n_sub=10, sub_len=10, rng=np.random.default_rng(5))
    only, counts = reward_dataset(
        "checkpoints", "pair", np.random.default_rng(5), train=train, **kw
    )
    assert counts == {"checkpoints": 40}
    for field in ("states", "labels", "total_timesteps", "starts", "members"):
        assert getattr(only, field).tobytes() == getattr(thesis, field).tobytes()
    d_rex = noise_dataset(noise, "pair", 0.3, np.random.default_rng(5), n_sub=10, sub_len=10)
    alone, counts = reward_dataset("noise", "pair", np.random.default_rng(5), noise=noise, **kw)
    assert counts == {"noise": 50} and alone.labels.tobytes() == d_rex.labels.tobytes()
    mixed, counts = reward_dataset(
        "mixed", "pair", np.random.default_rng(5), train=train, noise=noise, **kw
    )
    assert counts == {"checkpoints": 40, "noise": 50} and len(mixed) == 90
    # the thesis' tuples first, unchanged; the noise tuples after, from the same generator
    assert mixed.states[:40].tobytes() == thesis.states.tobytes()
    assert mixed.labels[:40].tobytes() == thesis.labels.tobytes()
    assert not np.array_equal(mixed.states[40:], d_rex.states)  # later draws of the generator
    assert mixed.members[:40].max() < 80 <= mixed.members[40:].min()  # pools one after another
    with pytest.raises(ValueError, match="demonstrations"):
        reward_dataset("both", "pair", np.random.default_rng(0), train=train)  # type: ignore[arg-type]


def test_concatenate_refuses_tuples_of_another_shape() -> None:
    noise = _noise_trajectories()
    a = noise_dataset(noise, "pair", 0.0, np.random.default_rng(0), n_sub=5, sub_len=10)
    b = noise_dataset(noise, "pair", 0.0, np.random.default_rng(0), n_sub=5, sub_len=12)
    with pytest.raises(ValueError, match="cannot be trained on together"):
        concatenate(a, b, 50)
    with pytest.raises(ValueError, match="smaller than first's pool"):
        concatenate(a, a, 3)


def test_a_prefnet_learns_the_quality_order_from_noise_labels_alone() -> None:
    """D-REX's premise on synthetic roll-outs whose quality falls with ε: labels that
    only say "less noise is better" teach a reward that ranks unseen roll-outs."""
    torch.set_num_threads(1)
    levels = tuple(round(0.05 * i, 2) for i in range(20))
    train = _noise_trajectories(levels=levels, per_level=2, length=100, seed=0)
    test = _noise_trajectories(
        levels=(0.02, 0.33, 0.48, 0.61, 0.87), per_level=2, length=100, seed=1
    )
    data = noise_dataset(train, "pair", 0.3, np.random.default_rng(0), n_sub=25, sub_len=20)
    net, history = train_prefnet(data, train_config(batch_size=16, epochs=10), seed=0)
    predicted = predict_returns(net, test)
    assert spearman(predicted, cumulative_rewards(test)) > 0.8
    assert spearman(predicted, -np.array([t.noise for t in test])) > 0.8
    assert history.val_accuracy[history.kept_epoch] > 0.8
