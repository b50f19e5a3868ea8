"""Trajectory records and files (table 4.1), split and sub-trajectories (section 4.1)."""

from __future__ import annotations

import dataclasses
import zipfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from snake_trex.preference.subtrajectories import sample_starts, sample_subtrajectories
from snake_trex.preference.trajectories import (
    OBS_DIM,
    Trajectory,
    TrajectoryFileError,
    cumulative_distances,
    cumulative_power_rewards,
    cumulative_rewards,
    load_trajectories,
    save_trajectories,
    split_train_test,
)
from snake_trex.testing.strategies import trajectory_sets
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories


def _traj(timestep: int, length: int = 5, value: float = 0.0) -> Trajectory:
    return Trajectory(
        states=np.full((length, OBS_DIM), value, np.float32),
        distance=np.full(length, 0.1),
        reward=np.arange(length, dtype=float),
        power_reward=np.ones(length),
        timestep=timestep,
    )


def _arrays(trajs: list[Trajectory]) -> dict[str, np.ndarray]:
    return {
        "format_version": np.array(2, dtype=np.int64),
        "task": np.array("snake"),
        "terminated": np.stack([t.terminated for t in trajs]),
        "states": np.stack([t.states for t in trajs]),
        "distance": np.stack([t.distance for t in trajs]),
        "reward": np.stack([t.reward for t in trajs]),
        "power_reward": np.stack([t.power_reward for t in trajs]),
        "timestep": np.array([t.timestep for t in trajs], dtype=np.int64),
    }


# ------------------------------------------------------------------ the record


def test_trajectory_is_validated_and_immutable() -> None:
    t = _traj(5000)
    assert t.states.dtype == np.float32 and t.reward.dtype == np.float64
    assert t.length == 5
    with pytest.raises(ValueError):
        t.states[0, 0] = 1.0  # read-only
    with pytest.raises(ValueError, match=r"states must have shape"):
        Trajectory(np.zeros((5,)), np.zeros(5), np.zeros(5), np.zeros(5), 0)
    with pytest.raises(ValueError, match=r"terminated must have shape \(5,\)"):
        Trajectory(np.zeros((5, 27)), np.zeros(5), np.zeros(5), None, 0, np.zeros(4, bool))
    with pytest.raises(ValueError, match=r"reward must have shape \(5,\)"):
        Trajectory(np.zeros((5, 27)), np.zeros(5), np.zeros(4), np.zeros(5), 0)
    with pytest.raises(ValueError, match="non-finite"):
        Trajectory(np.zeros((5, 27)), np.full(5, np.nan), np.zeros(5), np.zeros(5), 0)
    with pytest.raises(ValueError, match="non-negative"):
        Trajectory(np.zeros((5, 27)), np.zeros(5), np.zeros(5), np.zeros(5), -1)
    with pytest.raises(TypeError, match="integer"):
        Trajectory(np.zeros((5, 27)), np.zeros(5), np.zeros(5), np.zeros(5), 1.5)  # type: ignore[arg-type]


def test_a_standard_task_trajectory_has_no_power_reward_and_counts_terminations() -> None:
    t = Trajectory(np.zeros((4, 11)), np.ones(4), np.ones(4), None, 0, [0, 1, 0, 1])
    assert t.obs_dim == 11 and t.power_reward is None and t.cumulative_power_reward is None
    assert t.n_terminations == 2 and t.terminated.dtype == bool
    with pytest.raises(ValueError, match="without a power reward"):
        cumulative_power_rewards([t])
    assert _traj(0).n_terminations == 0  # no terminated given: no step terminated
    # return and distance are the first episode's (up to the first termination)
    assert t.episode_length == 2 and t.cumulative_reward == 2.0 and t.cumulative_distance == 2.0
    assert _traj(0).episode_length == 5 and _traj(0).cumulative_reward == 10.0


def test_a_standard_task_round_trips_and_refuses_another_task(tmp_path: Path) -> None:
    trajs = [
        Trajectory(np.full((4, 11), i, np.float32), np.ones(4), np.ones(4), None, i, [0, 1, 0, 0])
        for i in range(3)
    ]
    path = tmp_path / "hopper.npz"
    save_trajectories(path, trajs, task="Hopper-v5")
    with np.load(path) as archive:
        assert "power_reward" not in archive.files  # absent, not faked
    loaded = load_trajectories(path, "Hopper-v5")
    assert [t.n_terminations for t in loaded] == [1, 1, 1] and loaded[0].power_reward is None
    with pytest.raises(TrajectoryFileError, match=r"task 'Hopper-v5'.*'HalfCheetah-v5'"):
        load_trajectories(path, "HalfCheetah-v5")
    with pytest.raises(ValueError, match="every trajectory has a power reward or none"):
        with_power = Trajectory(np.zeros((4, 11)), np.ones(4), np.ones(4), np.ones(4), 9)
        save_trajectories(tmp_path / "mixed.npz", [trajs[0], with_power])


def test_cumulative_quantities() -> None:
    trajs = [_traj(0), _traj(5000, length=3)]
    assert cumulative_rewards(trajs).tolist() == [10.0, 3.0]
    assert cumulative_distances(trajs) == pytest.approx([0.5, 0.3])
    assert cumulative_power_rewards(trajs).tolist() == [5.0, 3.0]
    assert trajs[0].cumulative_reward == 10.0


# ------------------------------------------------------------------ files


@settings(
    max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(trajectory_sets())
def test_save_load_round_trip(tmp_path: Path, trajs: list[Trajectory]) -> None:
    path = tmp_path / "set.npz"
    save_trajectories(path, trajs[::-1])
    loaded = load_trajectories(path)
    expected = sorted(trajs, key=lambda t: t.timestep)
    assert [t.timestep for t in loaded] == [t.timestep for t in expected]
    for a, b in zip(loaded, expected, strict=True):
        for name in ("states", "distance", "reward", "power_reward"):
            assert np.array_equal(getattr(a, name), getattr(b, name))
            assert getattr(a, name).dtype == getattr(b, name).dtype
    assert [p.name for p in tmp_path.iterdir()] == ["set.npz"]  # no temp files left


def test_save_is_atomic_and_replaces(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = tmp_path / "set.npz"
    save_trajectories(path, [_traj(0)])
    save_trajectories(path, [_traj(0), _traj(5000)])
    assert len(load_trajectories(path)) == 2

    def broken(*args: object, **kwargs: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez_compressed", broken)
    with pytest.raises(OSError, match="disk full"):
        save_trajectories(path, [_traj(7)])
    assert len(load_trajectories(path)) == 2  # the old file is intact
    assert [p.name for p in tmp_path.iterdir()] == ["set.npz"]


def test_save_rejects_bad_sets(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="empty"):
        save_trajectories(tmp_path / "a.npz", [])
    with pytest.raises(ValueError, match="same length and size"):
        save_trajectories(tmp_path / "a.npz", [_traj(0, 5), _traj(1, 6)])
    with pytest.raises(ValueError, match="duplicate"):
        save_trajectories(tmp_path / "a.npz", [_traj(3), _traj(3)])


def test_load_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nope.npz"
    with pytest.raises(TrajectoryFileError, match=r"nope\.npz: trajectory file does not exist"):
        load_trajectories(path)


def test_load_truncated_and_garbage_files(tmp_path: Path) -> None:
    good = tmp_path / "good.npz"
    save_trajectories(good, [_traj(0, 200, 1.0), _traj(5000, 200, 2.0)])
    data = good.read_bytes()
    for cut in (10, len(data) // 2, len(data) - 30):
        bad = tmp_path / f"cut{cut}.npz"
        bad.write_bytes(data[:cut])
        with pytest.raises(TrajectoryFileError, match=rf"cut{cut}\.npz: .*(truncated|corrupt)"):
            load_trajectories(bad)
    single = tmp_path / "single.npz"
    with single.open("wb") as handle:
        np.save(handle, np.zeros(3))
    with pytest.raises(TrajectoryFileError, match=r"single\.npz: not an \.npz archive"):
        load_trajectories(single)
    garbage = tmp_path / "garbage.npz"
    garbage.write_bytes(b"this is not a zip archive at all")
    with pytest.raises(TrajectoryFileError, match=r"garbage\.npz"):
        load_trajectories(garbage)


def test_load_detects_a_corrupted_member(tmp_path: Path) -> None:
    good = tmp_path / "good.npz"
    save_trajectories(good, [_traj(0, 200, 1.0)])
    raw = bytearray(good.read_bytes())
    with zipfile.ZipFile(good) as archive:
        info = archive.getinfo("states.npy")
    middle = info.header_offset + 30 + len(info.filename) + info.compress_size // 2
    raw[middle : middle + 8] = b"\xff" * 8
    bad = tmp_path / "flipped.npz"
    bad.write_bytes(bytes(raw))
    with pytest.raises(TrajectoryFileError, match=r"flipped\.npz"):
        load_trajectories(bad)


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda a: a.pop("reward"), r"missing array\(s\) \['reward'\]"),
        (lambda a: a.update(extra=np.zeros(1)), r"unexpected array\(s\) \['extra'\]"),
        (lambda a: a.update(format_version=np.array(1)), "format_version"),
        (lambda a: a.update(states=a["states"][..., 0]), r"states must have shape \(N, Λ, D\)"),
        (lambda a: a.update(task=np.array(3)), "task must be a string"),
        (lambda a: a.update(terminated=a["terminated"][:, 1:]), "terminated must be bool"),
        (lambda a: a.update(states=a["states"].astype(np.float64)), "states must be float32"),
        (lambda a: a.update(distance=a["distance"][:, :-1]), r"distance must have shape \(2, 5\)"),
        (lambda a: a.update(reward=a["reward"].astype(np.float32)), "reward must be float64"),
        (lambda a: a.update(timestep=a["timestep"][:1]), r"timestep must have shape \(2,\)"),
        (lambda a: a.update(timestep=a["timestep"].astype(float)), "integer"),
        (lambda a: a.update(timestep=np.array([4, 4])), "duplicate"),
        (lambda a: a.update(timestep=np.array([-1, 4])), "negative"),
        (
            lambda a: a["power_reward"].__setitem__((0, 0), np.inf),
            "power_reward contains non-finite",
        ),
    ],
)
def test_load_names_the_file_and_the_problem(tmp_path: Path, mutate, message: str) -> None:
    arrays = _arrays([_traj(0), _traj(5000)])
    mutate(arrays)
    path = tmp_path / "bad.npz"
    np.savez_compressed(path, **arrays)
    with pytest.raises(TrajectoryFileError, match=rf"bad\.npz: .*{message}"):
        load_trajectories(path)


def test_load_sorts_by_timestep(tmp_path: Path) -> None:
    arrays = _arrays([_traj(10_000, value=2.0), _traj(0, value=0.0), _traj(5000, value=1.0)])
    path = tmp_path / "unsorted.npz"
    np.savez_compressed(path, **arrays)
    loaded = load_trajectories(path)
    assert [t.timestep for t in loaded] == [0, 5000, 10_000]
    assert [float(t.states[0, 0]) for t in loaded] == [0.0, 1.0, 2.0]


# ------------------------------------------------------------------ noise levels (D-REX)


def _noisy(index: int, noise: float) -> Trajectory:
    return dataclasses.replace(_traj(index, value=float(index)), noise=noise)


def test_noise_levels_round_trip_as_format_3(tmp_path: Path) -> None:
    trajs = [_noisy(i, eps) for i, eps in enumerate([0.0, 0.0, 0.35, 1.0])]
    path = tmp_path / "noise.npz"
    save_trajectories(path, trajs[::-1])
    with np.load(path) as archive:
        assert int(archive["format_version"]) == 3 and archive["noise"].dtype == np.float64
    loaded = load_trajectories(path, "snake")
    assert [t.noise for t in loaded] == [0.0, 0.0, 0.35, 1.0]
    assert [t.timestep for t in loaded] == [0, 1, 2, 3]  # the running index
    assert all(np.array_equal(a.states, b.states) for a, b in zip(loaded, trajs, strict=True))
    # without noise levels: format 2 and no noise member, as before format 3 existed
    plain = tmp_path / "plain.npz"
    save_trajectories(plain, [_traj(0), _traj(5000)])
    with np.load(plain) as archive:
        assert int(archive["format_version"]) == 2 and "noise" not in archive.files
    assert [t.noise for t in load_trajectories(plain)] == [None, None]
    with pytest.raises(ValueError, match="every trajectory has a noise level or none"):
        save_trajectories(tmp_path / "mixed.npz", [_noisy(0, 0.5), _traj(5000)])


@pytest.mark.parametrize("bad", [float("nan"), -0.1, 1.5, float("inf")])
def test_a_trajectory_refuses_a_bad_noise_level(bad: float) -> None:
    with pytest.raises(ValueError, match=r"noise must be in \[0, 1\]"):
        _noisy(0, bad)


def test_a_trajectory_refuses_a_noise_level_that_is_no_number() -> None:
    for bad in (True, "0.5"):
        with pytest.raises(TypeError, match="noise must be a number"):
            _noisy(0, bad)  # type: ignore[arg-type]


def _noise_arrays() -> dict[str, np.ndarray]:
    arrays = _arrays([_traj(0), _traj(1)])
    arrays["format_version"] = np.array(3, dtype=np.int64)
    arrays["noise"] = np.array([0.0, 0.5])
    return arrays


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (
            lambda a: a["noise"].__setitem__(0, np.nan),
            r"noise levels must be in \[0, 1\], got \[nan\]",
        ),
        (
            lambda a: a["noise"].__setitem__(1, -0.5),
            r"noise levels must be in \[0, 1\], got \[-0.5\]",
        ),
        (
            lambda a: a["noise"].__setitem__(1, 1.25),
            r"noise levels must be in \[0, 1\], got \[1.25\]",
        ),
        (lambda a: a.update(noise=a["noise"].astype(np.float32)), "noise must be float64"),
        (lambda a: a.update(noise=a["noise"][:1]), r"noise must have shape \(2,\)"),
        (lambda a: a.pop("noise"), "format 3 needs array 'noise'"),
        (lambda a: a.update(format_version=np.array(2)), "format 2 has no array 'noise'"),
        (
            lambda a: a.update(format_version=np.array(5)),
            "format_version must be the integer 2, 3 or 4",
        ),
    ],
)
def test_load_refuses_bad_noise_members(tmp_path: Path, mutate, message: str) -> None:
    arrays = _noise_arrays()
    mutate(arrays)
    path = tmp_path / "bad.npz"
    np.savez_compressed(path, **arrays)
    with pytest.raises(TrajectoryFileError, match=rf"bad\.npz: .*{message}"):
        load_trajectories(path)


# ------------------------------------------------------------------ split


def test_split_train_test_by_checkpoint_order() -> None:
    trajs = [_traj(5000 * i) for i in range(300)]
    train, test = split_train_test(trajs[::-1], 200, 100)
    assert [t.timestep for t in train] == [5000 * i for i in range(200)]
    assert [t.timestep for t in test] == [5000 * i for i in range(200, 300)]
    train, test = split_train_test([*trajs, _traj(5000 * 300)], 200, 100)
    assert test[-1].timestep == 5000 * 299  # trajectories beyond 300 are not used
    with pytest.raises(ValueError, match="need 200 \\+ 100"):
        split_train_test(trajs[:250], 200, 100)


# ------------------------------------------------------------------ sub-trajectories


def test_starts_cover_exactly_zero_to_b_inclusive() -> None:
    rng = np.random.default_rng(0)
    starts = sample_starts(length=55, n_sub=5000, sub_len=50, rng=rng)
    # b = Λ - λ - 1 = 4: every start in {0..4} occurs, nothing else.
    assert set(starts.tolist()) == {0, 1, 2, 3, 4}
    counts = np.bincount(starts)
    assert counts.min() > 900  # roughly uniform (1000 expected each)
    assert set(sample_starts(51, 100, 50, rng).tolist()) == {0}
    with pytest.raises(ValueError, match="too short"):
        sample_starts(50, 1, 50, rng)


def test_subtrajectories_are_slices_and_reproducible() -> None:
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=4, length=120), np.random.default_rng(1)
    )
    a = sample_subtrajectories(trajs, n_sub=7, sub_len=10, rng=np.random.default_rng(2))
    b = sample_subtrajectories(trajs, n_sub=7, sub_len=10, rng=np.random.default_rng(2))
    assert len(a) == 28
    assert a.states.shape == (28, 10, OBS_DIM) and a.states.dtype == np.float32
    assert np.array_equal(a.states, b.states) and np.array_equal(a.start, b.start)
    assert np.all((a.start >= 0) & (a.start <= 120 - 10 - 1))
    for j in range(len(a)):
        src = trajs[a.trajectory_index[j]]
        assert a.checkpoint_timestep[j] == src.timestep
        assert np.array_equal(a.states[j], src.states[a.start[j] : a.start[j] + 10])
    assert np.array_equal(a.total_timestep, a.checkpoint_timestep + a.start)
    assert a.trajectory_index.tolist() == np.repeat(np.arange(4), 7).tolist()


def test_subtrajectories_of_a_trajectory_with_terminations_stay_in_bounds() -> None:
    """A Hopper roll-out resets after a fall and goes on: its Λ steps are cut as any."""
    rng = np.random.default_rng(3)
    ended = np.zeros(60, bool)
    ended[[9, 30]] = True  # two falls, the environment reset after each
    trajs = [
        Trajectory(rng.standard_normal((60, 11)), np.ones(60), np.full(60, i), None, i, ended)
        for i in range(3)
    ]
    pool = sample_subtrajectories(trajs, n_sub=50, sub_len=20, rng=rng)
    assert pool.states.shape == (150, 20, 11)
    assert np.all(pool.start <= 60 - 20 - 1)
    # the first episode (10 steps to the first fall) is what the return measures
    assert pool.trajectory_return.tolist() == np.repeat([0.0, 10.0, 20.0], 50).tolist()
    with pytest.raises(ValueError, match="different observation sizes"):
        sample_subtrajectories([trajs[0], _traj(0, 60)], 2, 20, rng)


def test_paper_scale_subtrajectory_count() -> None:
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=200, length=1000), np.random.default_rng(0)
    )
    pool = sample_subtrajectories(trajs, rng=np.random.default_rng(1))
    assert len(pool) == 20_000
    assert pool.states.shape == (20_000, 50, OBS_DIM)
    assert pool.start.max() <= 949
