"""Trajectory records (table 4.1), their file format and the train/test split (section 4.1).

A trajectory ``τ_{t_i}`` is one roll-out of Λ steps played by the policy checkpointed at
timestep ``t_i``.  Per step it stores the observation ``s`` reached by the step (27 values
for the snake, section 2.4.1; a standard task's own observation otherwise), the travelled distance
``d`` in metres, the total reward ``r`` (eq. 2.30a for the snake, the task's own
reward otherwise), the power-consumption reward ``r^p`` (eq. 2.29a; the snake only,
``None`` for tasks that have none) and whether the step ended an episode by
termination (a Hopper that fell; the roll-out then resets and goes on, so a trajectory
always has Λ steps, as T-REX's MuJoCo roll-outs went on to a minimum length).

A roll-out recorded with its *steps* (format 4; every roll-out since issue 28) also
stores, per step, the action ``a`` the step applied (clipped to the action space, as the
environment received it), whether the step began an episode (``episode_start``: the
first step, and every step after a reset), and the observations those episodes began
from (``start_states``). With them each step is a whole ``(s, a, s')``: s' is
``states[k]``, s is ``states[k - 1]`` or, where the step began an episode, its start
state (:attr:`Trajectory.previous_states`), which the reward nets reading actions or
transitions need (``reward_net.inputs``, :mod:`snake_trex.preference.reward_inputs`).
Older files have no steps; :func:`load_trajectories` refuses them, naming the missing
array, when the caller's reward inputs need it.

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

    format_version  ()         int64    2; 3 with noise levels; 4 with the steps
    task            ()         str      "snake" or a Gymnasium id
    states          (N, Λ, D)  float32
    distance        (N, Λ)     float64
    reward          (N, Λ)     float64
    power_reward    (N, Λ)     float64  (only for a task with a power reward: the snake)
    terminated      (N, Λ)     bool
    timestep        (N,)       int64    unique, non-negative
    noise           (N,)       float64  ε in [0, 1] (format 3, and 4 with noise levels)
    actions         (N, Λ, A)  float32  the steps' actions (format 4 only, and required there)
    episode_start   (N, Λ)     bool     the step began an episode (format 4; column 0 all True)
    start_states    (K, D)     float32  the observations those K episodes began from, in
                                        order (format 4; K = the count of episode_start)

A set with its steps is written as format 4 (noise levels or not); a set without steps
as before format 4 existed: without noise levels as format 2, byte for byte as before
version 3 existed, with them as format 3, which a reader of format 2 refuses by its
version. Either every trajectory of a file has a noise level or none has, and likewise
its steps.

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

STEPS_FORMAT_VERSION = 4
"""Version of the format with the steps' ``actions``, ``episode_start`` and
``start_states`` (and ``noise`` when the set has noise levels)."""

DEFAULT_TASK = "snake"
"""The task of trajectories saved without one (the thesis' snake)."""

_FLOAT_FIELDS = ("distance", "reward", "power_reward")
_REQUIRED_FLOATS = ("distance", "reward")
_KEYS = frozenset({"format_version", "task", "states", "timestep", "terminated", *_REQUIRED_FLOATS})
_OPTIONAL_KEYS = frozenset({"power_reward"})
_NOISE_KEY = "noise"  # format 3's member
_STEP_KEYS = ("actions", "episode_start", "start_states")  # format 4's members

INPUT_MEMBERS: dict[str, tuple[str, ...]] = {
    "observation": (),
    "observation_action": ("actions",),
    "transition": ("episode_start", "start_states"),
}
"""The members a reward net of each ``reward_net.inputs`` kind needs beyond ``states``
(:mod:`snake_trex.preference.reward_inputs`): the actions, or what gives each step's
previous observation."""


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
        actions: (Λ, A) float32, the action each step applied; None for a trajectory
            recorded without its steps (a file older than format 4).
        episode_start: (Λ,) bool, True where a step began an episode (the first step,
            and each step after a reset); None without steps.
        start_states: (R, D) float32, the observations the R episodes began from, in
            order (R = the count of ``episode_start``); None without steps.

    ``actions``, ``episode_start`` and ``start_states`` come together or not at all.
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
    actions: np.ndarray | None = None
    episode_start: np.ndarray | None = None
    start_states: np.ndarray | None = None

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
        self._check_steps()

    def _check_steps(self) -> None:
        """Validate (and freeze) the steps' arrays: all three or none."""
        given = [n for n in _STEP_KEYS if getattr(self, n) is not None]
        if not given:
            return
        if len(given) != len(_STEP_KEYS):
            raise ValueError(f"{', '.join(_STEP_KEYS)}: give all three or none, got {given}")
        length, dim = self.states.shape
        actions = _frozen_array(self.actions, np.float32)
        if actions.ndim != 2 or actions.shape[0] != length or actions.shape[1] < 1:
            raise ValueError(f"actions must have shape ({length}, A), got {actions.shape}")
        starts = _frozen_array(self.episode_start, bool)
        if starts.shape != (length,) or not starts[0]:
            raise ValueError(f"episode_start must be ({length},) bool with the first step True")
        if bool(np.any(self.terminated[:-1] & ~starts[1:])):
            raise ValueError("episode_start: a step after a terminated one must begin an episode")
        start_states = _frozen_array(self.start_states, np.float32)
        n_starts = int(starts.sum())
        if start_states.shape != (n_starts, dim):
            raise ValueError(
                f"start_states must have shape ({n_starts}, {dim}), got {start_states.shape}"
            )
        for name, array in (("actions", actions), ("start_states", start_states)):
            if not np.all(np.isfinite(array)):
                raise ValueError(f"{name} contains non-finite values")
        object.__setattr__(self, "actions", actions)
        object.__setattr__(self, "episode_start", starts)
        object.__setattr__(self, "start_states", start_states)

    @property
    def has_steps(self) -> bool:
        """True when the trajectory holds its steps' actions and episode starts."""
        return self.actions is not None

    @property
    def action_dim(self) -> int | None:
        """Action size A, or None without steps."""
        return None if self.actions is None else int(self.actions.shape[1])

    @property
    def previous_states(self) -> np.ndarray | None:
        """(Λ, D) float32: the observation each step began from, s of its ``(s, a, s')``:
        the previous step's reached state, or the episode's start state where the step
        began one; None without steps."""
        if self.start_states is None:
            return None
        previous = np.empty_like(self.states)
        previous[1:] = self.states[:-1]
        previous[self.episode_start] = self.start_states
        previous.setflags(write=False)
        return previous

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
    with_steps = {t.has_steps for t in ordered}
    if len(with_steps) != 1:
        raise ValueError("either every trajectory has its steps (actions) or none has")
    if len({t.action_dim for t in ordered}) != 1:
        raise ValueError("all trajectories in one file must have actions of the same size")
    steps = with_steps == {True}
    version = STEPS_FORMAT_VERSION if steps else NOISE_FORMAT_VERSION if noisy else FORMAT_VERSION
    arrays = {
        "format_version": np.array(version, np.int64),
        "task": np.array(task),
        "states": np.stack([t.states for t in ordered]).astype(np.float32, copy=False),
        "terminated": np.stack([t.terminated for t in ordered]).astype(bool),
        "timestep": timesteps(ordered),
    }
    for name in _FLOAT_FIELDS if with_power == {True} else _REQUIRED_FLOATS:
        arrays[name] = np.stack([getattr(t, name) for t in ordered]).astype(np.float64)
    if noisy:
        arrays["noise"] = np.array([t.noise for t in ordered], dtype=np.float64)
    if steps:
        arrays["actions"] = np.stack([t.actions for t in ordered]).astype(np.float32)
        arrays["episode_start"] = np.stack([t.episode_start for t in ordered]).astype(bool)
        arrays["start_states"] = np.concatenate([t.start_states for t in ordered]).astype(
            np.float32
        )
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
            unexpected = sorted(names - _KEYS - _OPTIONAL_KEYS - {_NOISE_KEY, *_STEP_KEYS})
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


def load_trajectories(
    path: str | os.PathLike[str], task: str | None = None, inputs: str = "observation"
) -> list[Trajectory]:
    """Load and validate a trajectory file written by :func:`save_trajectories`.

    Checks the member names, the format version, the task (if ``task`` is given, the
    file must hold trajectories of that task), every shape and dtype (no silent
    casting: ``states`` must be float32, the per-step values float64, ``terminated``
    bool and ``timestep`` an integer type), finiteness and unique non-negative
    timesteps; a format-3 file must have ``noise`` (float64, each in [0, 1]), a
    format-2 file must not; a format-4 file must have the steps (``actions`` float32,
    ``episode_start`` bool starting every trajectory and every step after a terminated
    one, ``start_states`` float32 one per episode start), older formats must not.
    ``inputs`` (``reward_net.inputs``) names what the caller's reward nets read: a file
    without the members it needs (:data:`INPUT_MEMBERS`) is refused, naming the member.
    Returns the trajectories sorted by timestep.

    Raises:
        TrajectoryFileError: naming the file and the problem.
    """
    path = Path(path)
    if inputs not in INPUT_MEMBERS:
        raise ValueError(f"inputs: {inputs!r} is not one of {sorted(INPUT_MEMBERS)}")
    data = _read_archive(path)
    version = data["format_version"]
    versions = (FORMAT_VERSION, NOISE_FORMAT_VERSION, STEPS_FORMAT_VERSION)
    _check(
        path,
        version.shape == () and version.dtype.kind in "iu" and int(version) in versions,
        f"format_version must be the integer {FORMAT_VERSION}, {NOISE_FORMAT_VERSION} or "
        f"{STEPS_FORMAT_VERSION}, got {version!r}",
    )
    steps = int(version) == STEPS_FORMAT_VERSION
    if steps:
        missing = [k for k in _STEP_KEYS if k not in data]
        _check(path, not missing, f"format {STEPS_FORMAT_VERSION} needs array(s) {missing}")
    else:
        _check(
            path,
            not any(k in data for k in _STEP_KEYS),
            f"format {int(version)} has no arrays {list(_STEP_KEYS)} (the steps are format 4)",
        )
        noisy = int(version) == NOISE_FORMAT_VERSION
        _check(
            path,
            (_NOISE_KEY in data) == noisy,
            f"format {int(version)} {'needs' if noisy else 'has no'} array 'noise'"
            + ("" if noisy else " (noise levels are format 3)"),
        )
        needed = INPUT_MEMBERS[inputs]
        _check(
            path,
            not needed,
            f"no array {needed[0] if needed else ''!r}, which reward_net.inputs {inputs!r} "
            f"needs: a file of format {int(version)}, rolled out before the steps were stored "
            "(roll it out again)",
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
    actions, episode_start, start_states = _steps(path, data, terminated) if steps else [None] * 3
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
            actions=None if actions is None else actions[i],
            episode_start=None if episode_start is None else episode_start[i],
            start_states=None if start_states is None else start_states[i],
        )
        for i in order
    ]


def _steps(path: Path, data: dict[str, np.ndarray], terminated: np.ndarray) -> tuple[list, ...]:
    """Format 4's steps per trajectory: actions (Λ, A), episode starts (Λ,), start states
    (R_i, D); TrajectoryFileError naming the file and the problem."""
    n, length, dim = data["states"].shape
    actions, starts, start_states = (data[k] for k in _STEP_KEYS)
    _check(
        path,
        actions.ndim == 3 and actions.shape[:2] == (n, length) and actions.shape[2] >= 1,
        f"actions must have shape {(n, length)} + (A,), got {actions.shape}",
    )
    _check(path, actions.dtype == np.float32, f"actions must be float32, got {actions.dtype}")
    _check(
        path,
        starts.shape == (n, length) and starts.dtype == np.bool_,
        f"episode_start must be bool of shape {(n, length)}, got {starts.dtype} {starts.shape}",
    )
    _check(path, bool(starts[:, 0].all()), "episode_start: each trajectory's first step begins one")
    _check(
        path,
        not bool(np.any(terminated[:, :-1] & ~starts[:, 1:])),
        "episode_start: a step after a terminated one must begin an episode",
    )
    n_starts = int(starts.sum())
    _check(
        path,
        start_states.shape == (n_starts, dim) and start_states.dtype == np.float32,
        f"start_states must be float32 of shape ({n_starts}, {dim}) (one per episode start), "
        f"got {start_states.dtype} {start_states.shape}",
    )
    for name, array in (("actions", actions), ("start_states", start_states)):
        _check(path, bool(np.all(np.isfinite(array))), f"{name} contains non-finite values")
    bounds = np.cumsum(starts.sum(axis=1))[:-1]
    return list(actions), list(starts), np.split(start_states, bounds)
