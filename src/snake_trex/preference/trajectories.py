"""Trajectory records (table 4.1), their file format and the train/test split (section 4.1).

A trajectory ``τ_{t_i}`` is one episode of Λ steps played by the policy checkpointed at
timestep ``t_i``.  Per step it stores the observation ``s`` (27 values, section 2.4.1),
the travelled distance ``d`` in metres, the total reward ``r`` (eq. 2.30a) and the
power-consumption reward ``r^p`` (eq. 2.29a).

``timestep`` is the checkpoint's *environment timestep count* (``5000 * i`` in the
thesis, whose policy was checkpointed every 5000th step), not the checkpoint index
``i``.  The total timestep of a sub-trajectory is ``t_i + l_k`` (section 4.2); with
``t_i`` in environment steps the checkpoint dominates the start ``l_k < Λ``.

File format (one file holds a set of trajectories, all of the same length Λ): a
compressed ``.npz`` archive with exactly these members::

    format_version  ()         int64    == 1
    states          (N, Λ, 27) float32
    distance        (N, Λ)     float64
    reward          (N, Λ)     float64
    power_reward    (N, Λ)     float64
    timestep        (N,)       int64    unique, non-negative

Trajectories are written sorted by timestep and :func:`load_trajectories` returns
them sorted by timestep.  Loading never unpickles (``allow_pickle=False``); any
problem raises :class:`TrajectoryFileError` naming the file and the problem.
"""

from __future__ import annotations

import os
import zipfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from snake_trex.io import atomic_write

OBS_DIM = 27
"""Dimension of one observation ``s`` (26 degrees of freedom + target velocity, 2.4.1)."""

FORMAT_VERSION = 1
"""Version of the ``.npz`` trajectory file format written by :func:`save_trajectories`."""

_FLOAT_FIELDS = ("distance", "reward", "power_reward")
_KEYS = frozenset({"format_version", "states", "timestep", *_FLOAT_FIELDS})


class TrajectoryFileError(ValueError):
    """A trajectory file is missing, unreadable, truncated or has the wrong content."""


def _frozen_array(value: object, dtype: type) -> np.ndarray:
    array = np.array(value, dtype=dtype, copy=True)
    array.setflags(write=False)
    return array


@dataclass(frozen=True)
class Trajectory:
    """One trajectory ``τ_{t_i}`` of table 4.1.

    Attributes:
        states: observations per step, shape (Λ, 27), float32.
        distance: distance travelled per step in metres, shape (Λ,), float64.
        reward: total ground-truth reward per step (eq. 2.30a), shape (Λ,), float64.
        power_reward: power-consumption reward per step (eq. 2.29a), shape (Λ,), float64.
        timestep: environment timestep ``t_i`` of the checkpoint that produced it.

    The arrays are copied on construction and made read-only, so a trajectory is
    immutable.  Values must be finite.
    """

    states: np.ndarray
    distance: np.ndarray
    reward: np.ndarray
    power_reward: np.ndarray
    timestep: int

    def __post_init__(self) -> None:
        states = _frozen_array(self.states, np.float32)
        if states.ndim != 2 or states.shape[1] != OBS_DIM or states.shape[0] < 1:
            raise ValueError(
                f"states must have shape (Λ, {OBS_DIM}) with Λ >= 1, got {states.shape}"
            )
        length = states.shape[0]
        object.__setattr__(self, "states", states)
        for name in _FLOAT_FIELDS:
            array = _frozen_array(getattr(self, name), np.float64)
            if array.shape != (length,):
                raise ValueError(f"{name} must have shape ({length},), got {array.shape}")
            object.__setattr__(self, name, array)
        for name in ("states", *_FLOAT_FIELDS):
            if not np.all(np.isfinite(getattr(self, name))):
                raise ValueError(f"{name} contains non-finite values")
        if isinstance(self.timestep, bool) or not isinstance(self.timestep, int | np.integer):
            raise TypeError(f"timestep must be an integer, got {self.timestep!r}")
        if self.timestep < 0:
            raise ValueError(f"timestep must be non-negative, got {self.timestep}")
        object.__setattr__(self, "timestep", int(self.timestep))

    @property
    def length(self) -> int:
        """Number of steps Λ."""
        return int(self.states.shape[0])

    @property
    def cumulative_reward(self) -> float:
        """Undiscounted ground-truth return ``g = Σ r`` (section 5.3)."""
        return float(self.reward.sum())

    @property
    def cumulative_distance(self) -> float:
        """Cumulative distance ``g^d = Σ d`` in metres (section 5.2)."""
        return float(self.distance.sum())

    @property
    def cumulative_power_reward(self) -> float:
        """Cumulative power-consumption reward ``g^{r^p} = Σ r^p`` (section 5.2)."""
        return float(self.power_reward.sum())


def cumulative_rewards(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Ground-truth returns ``Σ r`` of each trajectory, shape (N,), float64."""
    return np.array([t.cumulative_reward for t in trajectories], dtype=np.float64)


def cumulative_distances(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Cumulative distances ``Σ d`` of each trajectory, shape (N,), float64."""
    return np.array([t.cumulative_distance for t in trajectories], dtype=np.float64)


def cumulative_power_rewards(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Cumulative power rewards ``Σ r^p`` of each trajectory, shape (N,), float64."""
    return np.array([t.cumulative_power_reward for t in trajectories], dtype=np.float64)


def timesteps(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Checkpoint timesteps ``t_i`` of each trajectory, shape (N,), int64."""
    return np.array([t.timestep for t in trajectories], dtype=np.int64)


def sort_by_timestep(trajectories: Sequence[Trajectory]) -> list[Trajectory]:
    """Trajectories in checkpoint order; raise ValueError on duplicate timesteps."""
    ordered = sorted(trajectories, key=lambda t: t.timestep)
    ts = timesteps(ordered)
    if ts.size > 1 and np.any(np.diff(ts) == 0):
        duplicates = sorted({int(t) for t in ts[1:][np.diff(ts) == 0]})
        raise ValueError(f"duplicate checkpoint timesteps: {duplicates}")
    return ordered


def split_train_test(
    trajectories: Sequence[Trajectory], n_train: int = 200, n_test: int = 100
) -> tuple[list[Trajectory], list[Trajectory]]:
    """Section 4.1 split: the first ``n_train`` trajectories by checkpoint order for
    training, the next ``n_test`` for extrapolation (testing).

    The trajectories are ordered by timestep first.  Trajectories after the first
    ``n_train + n_test`` are not used.  Raises ValueError if there are fewer.
    """
    if n_train < 1 or n_test < 0:
        raise ValueError(f"need n_train >= 1 and n_test >= 0, got {n_train}, {n_test}")
    ordered = sort_by_timestep(trajectories)
    if len(ordered) < n_train + n_test:
        raise ValueError(
            f"need {n_train} + {n_test} = {n_train + n_test} trajectories, got {len(ordered)}"
        )
    return ordered[:n_train], ordered[n_train : n_train + n_test]


# --------------------------------------------------------------------------- I/O


def save_trajectories(path: str | os.PathLike[str], trajectories: Sequence[Trajectory]) -> None:
    """Write ``trajectories`` to ``path`` in the ``.npz`` format described above.

    Atomic: the archive is written to a temporary file in the same directory and then
    moved over ``path`` with ``os.replace``, so readers never see a half-written file.
    Raises ValueError if the set is empty, the lengths differ or timesteps repeat.
    """
    path = Path(path)
    if len(trajectories) == 0:
        raise ValueError("cannot save an empty set of trajectories")
    ordered = sort_by_timestep(trajectories)
    lengths = {t.length for t in ordered}
    if len(lengths) != 1:
        raise ValueError(f"all trajectories in one file must have the same length, got {lengths}")
    arrays = {
        "format_version": np.array(FORMAT_VERSION, dtype=np.int64),
        "states": np.stack([t.states for t in ordered]).astype(np.float32, copy=False),
        "timestep": timesteps(ordered),
    }
    for name in _FLOAT_FIELDS:
        arrays[name] = np.stack([getattr(t, name) for t in ordered]).astype(np.float64)
    atomic_write(path, lambda handle: np.savez_compressed(handle, **arrays))


def _read_archive(path: Path) -> dict[str, np.ndarray]:
    if not path.is_file():
        raise TrajectoryFileError(f"{path}: trajectory file does not exist")
    try:
        loaded = np.load(path, allow_pickle=False)
        if not isinstance(loaded, np.lib.npyio.NpzFile):
            raise TrajectoryFileError(f"{path}: not an .npz archive (a single array?)")
        with loaded as archive:
            names = set(archive.files)
            missing = sorted(_KEYS - names)
            if missing:
                raise TrajectoryFileError(f"{path}: missing array(s) {missing}")
            unexpected = sorted(names - _KEYS)
            if unexpected:
                raise TrajectoryFileError(f"{path}: unexpected array(s) {unexpected}")
            return {name: archive[name] for name in sorted(_KEYS)}
    except TrajectoryFileError:
        raise
    except (zipfile.BadZipFile, EOFError, OSError, ValueError, KeyError) as exc:
        # Truncated or corrupt archives surface as any of these (zlib errors are
        # OSError/ValueError subclasses or zipfile.BadZipFile depending on where the
        # damage is).
        raise TrajectoryFileError(
            f"{path}: not a readable trajectory archive (truncated or corrupt?): {exc}"
        ) from exc
    except Exception as exc:  # zlib.error and other decoder failures
        raise TrajectoryFileError(f"{path}: cannot read trajectory archive: {exc!r}") from exc


def _check(path: Path, condition: bool, problem: str) -> None:
    if not condition:
        raise TrajectoryFileError(f"{path}: {problem}")


def load_trajectories(path: str | os.PathLike[str]) -> list[Trajectory]:
    """Load and validate a trajectory file written by :func:`save_trajectories`.

    Checks the member names, the format version, every shape and dtype (no silent
    casting: ``states`` must be float32, the per-step values float64 and ``timestep``
    an integer type), finiteness and unique non-negative timesteps.  Returns the
    trajectories sorted by timestep.

    Raises:
        TrajectoryFileError: naming the file and the problem.
    """
    path = Path(path)
    data = _read_archive(path)
    version = data["format_version"]
    _check(
        path,
        version.shape == () and version.dtype.kind in "iu" and int(version) == FORMAT_VERSION,
        f"format_version must be the integer {FORMAT_VERSION}, got {version!r}",
    )
    states = data["states"]
    _check(
        path,
        states.ndim == 3 and states.shape[2] == OBS_DIM,
        f"states must have shape (N, Λ, {OBS_DIM}), got {states.shape}",
    )
    n, length, _ = states.shape
    _check(
        path,
        n >= 1 and length >= 1,
        f"states must hold N >= 1 trajectories of Λ >= 1 steps, got {states.shape}",
    )
    _check(path, states.dtype == np.float32, f"states must be float32, got {states.dtype}")
    for name in _FLOAT_FIELDS:
        array = data[name]
        _check(
            path,
            array.shape == (n, length),
            f"{name} must have shape {(n, length)}, got {array.shape}",
        )
        _check(path, array.dtype == np.float64, f"{name} must be float64, got {array.dtype}")
    ts = data["timestep"]
    _check(path, ts.shape == (n,), f"timestep must have shape ({n},), got {ts.shape}")
    _check(path, ts.dtype.kind in "iu", f"timestep must be an integer array, got {ts.dtype}")
    _check(path, bool(np.all(ts >= 0)), "timestep contains negative values")
    _check(path, np.unique(ts).size == n, "timestep contains duplicate values")
    for name in ("states", *_FLOAT_FIELDS):
        _check(path, bool(np.all(np.isfinite(data[name]))), f"{name} contains non-finite values")
    order = np.argsort(ts, kind="stable")
    return [
        Trajectory(
            states=states[i],
            distance=data["distance"][i],
            reward=data["reward"][i],
            power_reward=data["power_reward"][i],
            timestep=int(ts[i]),
        )
        for i in order
    ]
