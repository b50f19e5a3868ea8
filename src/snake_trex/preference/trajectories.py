"""Trajectory records (table 4.1), their file format and the train/test split (section 4.1).

A trajectory ``τ_{t_i}`` is one roll-out of Λ steps played by the policy checkpointed at
timestep ``t_i``.  Per step it stores the observation ``s`` (27 values for the snake,
section 2.4.1; a standard task's own observation otherwise), the travelled distance
``d`` in metres, the total reward ``r`` (eq. 2.30a for the snake, the task's own
reward otherwise), the power-consumption reward ``r^p`` (eq. 2.29a; the snake only,
``None`` for tasks that have none) and whether the step ended an episode by
termination (a Hopper that fell; the roll-out then resets and goes on, so a trajectory
always has Λ steps, as T-REX's MuJoCo roll-outs went on to a minimum length).

The measures of a trajectory (its return ``Σ r``, distance and power reward) are those
of its first episode, the episode as the task defines it; the steps after a reset only
add states (for sub-trajectories).  For the snake and HalfCheetah, whose episodes never
terminate early, that is all Λ steps.

``timestep`` is the checkpoint's *environment timestep count* (``5000 * i`` in the
thesis, whose policy was checkpointed every 5000th step), not the checkpoint index
``i``.  The total timestep of a sub-trajectory is ``t_i + l_k`` (section 4.2); with
``t_i`` in environment steps the checkpoint dominates the start ``l_k < Λ``.

A *noise* trajectory (D-REX, Brown, Goo and Niekum 2019; beyond the thesis) is a
roll-out of one checkpoint with ε-greedy action noise (:mod:`snake_trex.rl.noise_rollout`);
its ``noise`` is ε in [0, 1] and its ``timestep`` is the roll-out's running index in its
file (0, 1, ...; every roll-out comes from the same checkpoint, and timesteps are unique
per file), not a checkpoint timestep. The checkpoints' demonstrations have no noise
level (``noise`` None).

File format (one file holds a set of trajectories of one task, all of the same length
Λ and observation size D): a compressed ``.npz`` archive with exactly these members::

    format_version  ()         int64    2, or 3 for a file with noise levels
    task            ()         str      "snake" or a Gymnasium id
    states          (N, Λ, D)  float32
    distance        (N, Λ)     float64
    reward          (N, Λ)     float64
    power_reward    (N, Λ)     float64  (only for a task with a power reward: the snake)
    terminated      (N, Λ)     bool
    timestep        (N,)       int64    unique, non-negative
    noise           (N,)       float64  ε in [0, 1] (format 3 only, and required there)

A set without noise levels is written as format 2, byte for byte as before version 3
existed (the checkpoints' demonstrations); a set with noise levels as format 3, which
a reader of format 2 refuses by its version. Either every trajectory of a file has a
noise level or none has.

Trajectories are written sorted by timestep and :func:`load_trajectories` returns
them sorted by timestep.  Loading never unpickles (``allow_pickle=False``); any
problem, a file of another task included, raises :class:`TrajectoryFileError` naming
the file and the problem.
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
"""Dimension of the snake's observation ``s`` (26 degrees of freedom + target velocity, 2.4.1)."""

FORMAT_VERSION = 2
"""Version of the ``.npz`` trajectory file format of trajectories without noise levels."""

NOISE_FORMAT_VERSION = 3
"""Version of the format with the ``noise`` member (D-REX's noise roll-outs)."""

DEFAULT_TASK = "snake"
"""The task of trajectories saved without one (the thesis' snake)."""

_FLOAT_FIELDS = ("distance", "reward", "power_reward")
_REQUIRED_FLOATS = ("distance", "reward")
_KEYS = frozenset({"format_version", "task", "states", "timestep", "terminated", *_REQUIRED_FLOATS})
_OPTIONAL_KEYS = frozenset({"power_reward"})
_NOISE_KEY = "noise"  # format 3's member


class TrajectoryFileError(ValueError):
    """A trajectory file is missing, unreadable, truncated or has the wrong content."""


def check_noise_level(value: object) -> float:
    """ε of a noise roll-out as a float; ValueError unless a real number in [0, 1]."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise TypeError(f"noise must be a number in [0, 1], got {value!r}")
    noise = float(value)
    if not 0.0 <= noise <= 1.0:  # NaN fails too
        raise ValueError(f"noise must be in [0, 1], got {noise}")
    return noise


def _frozen_array(value: object, dtype: type) -> np.ndarray:
    array = np.array(value, dtype=dtype, copy=True)
    array.setflags(write=False)
    return array


@dataclass(frozen=True)
class Trajectory:
    """One trajectory ``τ_{t_i}`` of table 4.1.

    Attributes:
        states: observations per step, shape (Λ, D), float32 (D = 27 for the snake).
        distance: distance travelled per step in metres, shape (Λ,), float64.
        reward: total ground-truth reward per step (eq. 2.30a), shape (Λ,), float64.
        power_reward: power-consumption reward per step (eq. 2.29a), shape (Λ,), float64,
            or None for a task without one.
        timestep: environment timestep ``t_i`` of the checkpoint that produced it.
        terminated: (Λ,) bool, True where a step ended an episode by termination (the
            roll-out reset the environment after it); None means no step did.
        noise: ε of a D-REX noise roll-out (the probability of a random action per
            step), in [0, 1]; None for a checkpoint's demonstration. A noise
            trajectory's ``timestep`` is its running index in its file.

    The arrays are copied on construction and made read-only, so a trajectory is
    immutable.  Values must be finite.
    """

    states: np.ndarray
    distance: np.ndarray
    reward: np.ndarray
    power_reward: np.ndarray | None
    timestep: int
    terminated: np.ndarray | None = None
    noise: float | None = None

    def __post_init__(self) -> None:
        states = _frozen_array(self.states, np.float32)
        if states.ndim != 2 or states.shape[1] < 1 or states.shape[0] < 1:
            raise ValueError(f"states must have shape (Λ, D) with Λ, D >= 1, got {states.shape}")
        length = states.shape[0]
        object.__setattr__(self, "states", states)
        present = [n for n in _FLOAT_FIELDS if getattr(self, n) is not None]
        if "distance" not in present or "reward" not in present:
            raise ValueError("distance and reward are required")
        for name in present:
            array = _frozen_array(getattr(self, name), np.float64)
            if array.shape != (length,):
                raise ValueError(f"{name} must have shape ({length},), got {array.shape}")
            object.__setattr__(self, name, array)
        for name in ("states", *present):
            if not np.all(np.isfinite(getattr(self, name))):
                raise ValueError(f"{name} contains non-finite values")
        terminated = np.zeros(length, dtype=bool) if self.terminated is None else self.terminated
        terminated = _frozen_array(terminated, bool)
        if terminated.shape != (length,):
            raise ValueError(f"terminated must have shape ({length},), got {terminated.shape}")
        object.__setattr__(self, "terminated", terminated)
        if isinstance(self.timestep, bool) or not isinstance(self.timestep, int | np.integer):
            raise TypeError(f"timestep must be an integer, got {self.timestep!r}")
        if self.timestep < 0:
            raise ValueError(f"timestep must be non-negative, got {self.timestep}")
        object.__setattr__(self, "timestep", int(self.timestep))
        if self.noise is not None:
            object.__setattr__(self, "noise", check_noise_level(self.noise))

    @property
    def length(self) -> int:
        """Number of steps Λ."""
        return int(self.states.shape[0])

    @property
    def episode_length(self) -> int:
        """Steps of the roll-out's first episode: up to and including its first terminated
        step, else all Λ (the snake's and HalfCheetah's episodes never terminate)."""
        ends = np.flatnonzero(self.terminated)
        return int(ends[0]) + 1 if ends.size else self.length

    @property
    def cumulative_reward(self) -> float:
        """Undiscounted ground-truth return ``g = Σ r`` (section 5.3) of the first episode
        (:attr:`episode_length` steps: all Λ unless the task terminated early), the return
        of the episode as the task defines it; the steps after a reset only give states."""
        return float(self.reward[: self.episode_length].sum())

    @property
    def cumulative_distance(self) -> float:
        """Cumulative distance ``g^d = Σ d`` in metres (section 5.2) of the first episode."""
        return float(self.distance[: self.episode_length].sum())

    @property
    def obs_dim(self) -> int:
        """Observation size D."""
        return int(self.states.shape[1])

    @property
    def cumulative_power_reward(self) -> float | None:
        """Cumulative power-consumption reward ``g^{r^p} = Σ r^p`` (section 5.2) of the first
        episode; None for a task without a power reward."""
        if self.power_reward is None:
            return None
        return float(self.power_reward[: self.episode_length].sum())

    @property
    def n_terminations(self) -> int:
        """Episodes that ended by termination inside the roll-out (falls of a Hopper)."""
        return int(np.count_nonzero(self.terminated))


def cumulative_rewards(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Ground-truth returns ``Σ r`` of each trajectory, shape (N,), float64."""
    return np.array([t.cumulative_reward for t in trajectories], dtype=np.float64)


def cumulative_distances(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Cumulative distances ``Σ d`` of each trajectory, shape (N,), float64."""
    return np.array([t.cumulative_distance for t in trajectories], dtype=np.float64)


def cumulative_power_rewards(trajectories: Sequence[Trajectory]) -> np.ndarray:
    """Cumulative power rewards ``Σ r^p`` of each trajectory, shape (N,), float64."""
    values = [t.cumulative_power_reward for t in trajectories]
    if any(v is None for v in values):
        raise ValueError("power rewards: a trajectory of a task without a power reward")
    return np.array(values, dtype=np.float64)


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


def save_trajectories(
    path: str | os.PathLike[str], trajectories: Sequence[Trajectory], task: str = DEFAULT_TASK
) -> None:
    """Write ``trajectories`` of ``task`` to ``path`` in the ``.npz`` format described above.

    Atomic: the archive is written to a temporary file in the same directory and then
    moved over ``path`` with ``os.replace``, so readers never see a half-written file.
    Raises ValueError if the set is empty, the lengths or observation sizes differ, some
    but not all have a power reward or a noise level, or timesteps repeat.
    """
    path = Path(path)
    if len(trajectories) == 0:
        raise ValueError("cannot save an empty set of trajectories")
    ordered = sort_by_timestep(trajectories)
    shapes = {t.states.shape for t in ordered}
    if len(shapes) != 1:
        raise ValueError(
            f"all trajectories in one file must have the same length and size, got {shapes}"
        )
    with_power = {t.power_reward is not None for t in ordered}
    if len(with_power) != 1:
        raise ValueError("either every trajectory has a power reward or none has")
    with_noise = {t.noise is not None for t in ordered}
    if len(with_noise) != 1:
        raise ValueError("either every trajectory has a noise level or none has")
    noisy = with_noise == {True}
    arrays = {
        "format_version": np.array(NOISE_FORMAT_VERSION if noisy else FORMAT_VERSION, np.int64),
        "task": np.array(task),
        "states": np.stack([t.states for t in ordered]).astype(np.float32, copy=False),
        "terminated": np.stack([t.terminated for t in ordered]).astype(bool),
        "timestep": timesteps(ordered),
    }
    for name in _FLOAT_FIELDS if with_power == {True} else _REQUIRED_FLOATS:
        arrays[name] = np.stack([getattr(t, name) for t in ordered]).astype(np.float64)
    if noisy:
        arrays["noise"] = np.array([t.noise for t in ordered], dtype=np.float64)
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
            unexpected = sorted(names - _KEYS - _OPTIONAL_KEYS - {_NOISE_KEY})
            if unexpected:
                raise TrajectoryFileError(f"{path}: unexpected array(s) {unexpected}")
            return {name: archive[name] for name in sorted(names)}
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


def load_trajectories(path: str | os.PathLike[str], task: str | None = None) -> list[Trajectory]:
    """Load and validate a trajectory file written by :func:`save_trajectories`.

    Checks the member names, the format version, the task (if ``task`` is given, the
    file must hold trajectories of that task), every shape and dtype (no silent
    casting: ``states`` must be float32, the per-step values float64, ``terminated``
    bool and ``timestep`` an integer type), finiteness and unique non-negative
    timesteps; a format-3 file must have ``noise`` (float64, each in [0, 1]), a
    format-2 file must not.  Returns the trajectories sorted by timestep.

    Raises:
        TrajectoryFileError: naming the file and the problem.
    """
    path = Path(path)
    data = _read_archive(path)
    version = data["format_version"]
    versions = (FORMAT_VERSION, NOISE_FORMAT_VERSION)
    _check(
        path,
        version.shape == () and version.dtype.kind in "iu" and int(version) in versions,
        f"format_version must be the integer {FORMAT_VERSION} or {NOISE_FORMAT_VERSION}, "
        f"got {version!r}",
    )
    noisy = int(version) == NOISE_FORMAT_VERSION
    _check(
        path,
        (_NOISE_KEY in data) == noisy,
        f"format {int(version)} {'needs' if noisy else 'has no'} array 'noise'"
        + ("" if noisy else " (noise levels are format 3)"),
    )
    stored_task = data["task"]
    _check(
        path,
        stored_task.shape == () and stored_task.dtype.kind == "U",
        f"task must be a string, got {stored_task!r}",
    )
    if task is not None:
        _check(
            path,
            str(stored_task) == task,
            f"trajectories of task {str(stored_task)!r}, but the parameters are for {task!r}",
        )
    states = data["states"]
    _check(
        path,
        states.ndim == 3 and states.shape[2] >= 1,
        f"states must have shape (N, Λ, D), got {states.shape}",
    )
    n, length, _ = states.shape
    _check(
        path,
        n >= 1 and length >= 1,
        f"states must hold N >= 1 trajectories of Λ >= 1 steps, got {states.shape}",
    )
    _check(path, states.dtype == np.float32, f"states must be float32, got {states.dtype}")
    floats = [name for name in _FLOAT_FIELDS if name in data]
    for name in floats:
        array = data[name]
        _check(
            path,
            array.shape == (n, length),
            f"{name} must have shape {(n, length)}, got {array.shape}",
        )
        _check(path, array.dtype == np.float64, f"{name} must be float64, got {array.dtype}")
    terminated = data["terminated"]
    _check(
        path,
        terminated.shape == (n, length) and terminated.dtype == np.bool_,
        f"terminated must be bool of shape {(n, length)}, got {terminated.dtype} "
        f"{terminated.shape}",
    )
    ts = data["timestep"]
    _check(path, ts.shape == (n,), f"timestep must have shape ({n},), got {ts.shape}")
    _check(path, ts.dtype.kind in "iu", f"timestep must be an integer array, got {ts.dtype}")
    _check(path, bool(np.all(ts >= 0)), "timestep contains negative values")
    _check(path, np.unique(ts).size == n, "timestep contains duplicate values")
    for name in ("states", *floats):
        _check(path, bool(np.all(np.isfinite(data[name]))), f"{name} contains non-finite values")
    noise = data.get(_NOISE_KEY)
    if noise is not None:
        _check(path, noise.shape == (n,), f"noise must have shape ({n},), got {noise.shape}")
        _check(path, noise.dtype == np.float64, f"noise must be float64, got {noise.dtype}")
        bad = noise[~((noise >= 0.0) & (noise <= 1.0))]  # NaN is outside too
        _check(path, bad.size == 0, f"noise levels must be in [0, 1], got {bad.tolist()}")
    order = np.argsort(ts, kind="stable")
    power = data.get("power_reward")
    return [
        Trajectory(
            states=states[i],
            distance=data["distance"][i],
            reward=data["reward"][i],
            power_reward=None if power is None else power[i],
            timestep=int(ts[i]),
            terminated=terminated[i],
            noise=None if noise is None else float(noise[i]),
        )
        for i in order
    ]
