"""What R̂ reads of a step: the reward net's inputs (``reward_net.inputs``; beyond the thesis).

One step of a roll-out is ``(s, a, s')``: the observation s the action a was chosen on
and the observation s' it reached. The thesis' PrefNet reads s' alone (section 4.3: the
state stored per step, table 4.1, and the one the reward wrapper scores, section 4.4).
Three kinds of input (issue 28):

* ``observation``: ``x = s'`` (D values), the thesis;
* ``observation_action``: ``x = [s', a]`` (D + A), T-REX's ``include_action``;
* ``transition``: ``x = [s, s']`` (2 D).

Every kind holds s', so each new kind adds one thing to the thesis' input: the action,
or the observation before. Training and RL read the same step the same way (the
sub-trajectories here, the wrapper's batch of the vectorised environments in
:mod:`snake_trex.rl.reward_wrapper`). T-REX's MuJoCo code paired each action with the
observation it was chosen on when it cut training snippets, ``(s, a)``, but its reward
wrapper scored the observation a step returned with that step's action, ``(s', a)``;
here both are ``(s', a)``. The action is the one the environment received (clipped to
the action space). Where a step began an episode, its s is the episode's start state
(a reset), never the previous episode's last state, in training as in RL.

:class:`InputLayout` fixes the order of the values; :func:`assemble` builds the inputs
of a batch of steps and :func:`trajectory_inputs` those of a recorded trajectory
(which needs its steps for the new kinds: :attr:`Trajectory.has_steps`). The snake's
input groups and mask (:mod:`snake_trex.envs.input_groups`) name observation columns;
:func:`expand_mask` and :func:`expand_groups` apply them to every observation of the
inputs (both of a transition) and never to the action. Pure numpy, no torch.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from snake_trex.preference.train_config import REWARD_INPUTS
from snake_trex.preference.trajectories import INPUT_MEMBERS, Trajectory

INPUT_CODES: dict[str, int] = {"observation": 0, "observation_action": 1, "transition": 2}
"""The kind's code in a saved net (PrefNet's ``input_layout`` buffer); never renumbered."""

ACTION_GROUP = "action"
"""The name of the action's columns among the expanded input groups."""

Ranges = tuple[tuple[int, int], ...]
"""Half-open column ranges [lo, hi) of the inputs."""


@dataclass(frozen=True)
class InputLayout:
    """The order of a reward net's input values (module docstring).

    Attributes:
        inputs: the kind, one of ``reward_net.inputs``' values.
        obs_dim: D, the observation size.
        action_dim: A for ``observation_action``, 0 for the kinds without the action.
    """

    inputs: str
    obs_dim: int
    action_dim: int = 0

    def __post_init__(self) -> None:
        if self.inputs not in REWARD_INPUTS:
            raise ValueError(f"reward inputs: {self.inputs!r} is not one of {REWARD_INPUTS}")
        if self.obs_dim < 1:
            raise ValueError(f"obs_dim must be >= 1, got {self.obs_dim}")
        if self.reads_actions != (self.action_dim >= 1) or self.action_dim < 0:
            need = "an action size >= 1" if self.reads_actions else "action size 0"
            raise ValueError(f"reward inputs {self.inputs!r} need {need}, got {self.action_dim}")

    @classmethod
    def of(cls, inputs: str, obs_dim: int, action_dim: int | None = None) -> InputLayout:
        """The layout of ``inputs`` for a task of these sizes (the action size is kept
        only by the kind that reads actions; it must be given for that kind)."""
        if inputs == "observation_action":
            if action_dim is None:
                raise ValueError("reward inputs 'observation_action' need the action size")
            return cls(inputs, obs_dim, action_dim)
        return cls(inputs, obs_dim, 0)

    @property
    def reads_actions(self) -> bool:
        return self.inputs == "observation_action"

    @property
    def reads_previous(self) -> bool:
        return self.inputs == "transition"

    @property
    def size(self) -> int:
        """The net's input size: D, D + A or 2 D."""
        return self.obs_dim * (2 if self.reads_previous else 1) + self.action_dim

    @property
    def observation_offsets(self) -> tuple[int, ...]:
        """Where each observation of the inputs begins: (0,), or (0, D) for [s, s']."""
        return (0, self.obs_dim) if self.reads_previous else (0,)

    def describe(self) -> str:
        """The layout in words, for error messages."""
        d, a = self.obs_dim, self.action_dim
        text = {
            "observation": f"s' ({d})",
            "observation_action": f"[s' ({d}), a ({a})]",
            "transition": f"[s ({d}), s' ({d})]",
        }[self.inputs]
        return f"reward inputs {self.inputs!r}: {text} = {self.size} values"


def _require_steps(trajectory: Trajectory, inputs: str) -> None:
    """ValueError when ``inputs`` needs the trajectory's steps and it has none."""
    if inputs != "observation" and not trajectory.has_steps:
        missing = ", ".join(INPUT_MEMBERS[inputs])
        raise ValueError(
            f"reward inputs {inputs!r}: the trajectory (timestep {trajectory.timestep}) has "
            f"no {missing} (recorded without its steps)"
        )


def layout_of(trajectories: Sequence[Trajectory], inputs: str) -> InputLayout:
    """The layout of ``inputs`` for these trajectories' observation and action sizes."""
    if not trajectories:
        raise ValueError("need at least one trajectory")
    first = trajectories[0]
    _require_steps(first, inputs)
    return InputLayout.of(inputs, first.obs_dim, first.action_dim)


def assemble(
    layout: InputLayout,
    states: np.ndarray,
    actions: np.ndarray | None = None,
    previous_states: np.ndarray | None = None,
) -> np.ndarray:
    """The inputs of a batch of steps, (..., layout.size) float32.

    ``states`` (..., D) are the reached observations s'; ``actions`` (..., A) the steps'
    actions (``observation_action`` only); ``previous_states`` (..., D) the observations
    the steps began from (``transition`` only). ValueError naming what is missing or
    of the wrong size: a transition net cannot score single states, nor an
    observation-action net observations alone.
    """
    states = np.asarray(states, dtype=np.float32)
    if states.shape[-1:] != (layout.obs_dim,):
        raise ValueError(
            f"{layout.describe()}: observations must have size {layout.obs_dim}, got {states.shape}"
        )
    if layout.reads_actions:
        if actions is None:
            raise ValueError(f"{layout.describe()}: the steps' actions are missing")
        actions = np.asarray(actions, dtype=np.float32)
        if actions.shape != (*states.shape[:-1], layout.action_dim):
            raise ValueError(
                f"{layout.describe()}: actions must have shape "
                f"{(*states.shape[:-1], layout.action_dim)}, got {actions.shape}"
            )
        return np.concatenate([states, actions], axis=-1)
    if layout.reads_previous:
        if previous_states is None:
            raise ValueError(
                f"{layout.describe()}: the observations the steps began from are missing "
                "(a transition net does not score single states)"
            )
        previous = np.asarray(previous_states, dtype=np.float32)
        if previous.shape != states.shape:
            raise ValueError(
                f"{layout.describe()}: previous observations must have shape {states.shape}, "
                f"got {previous.shape}"
            )
        return np.concatenate([previous, states], axis=-1)
    return states


def trajectory_inputs(trajectory: Trajectory, layout: InputLayout) -> np.ndarray:
    """The inputs of every step of ``trajectory``, (Λ, layout.size) float32.

    ValueError when the kind needs the trajectory's steps and it has none (a
    trajectory recorded before format 4: :data:`INPUT_MEMBERS` names what is missing).
    """
    _require_steps(trajectory, layout.inputs)
    return assemble(layout, trajectory.states, trajectory.actions, trajectory.previous_states)


def expand_mask(layout: InputLayout, observation_mask: Sequence[float]) -> tuple[float, ...]:
    """An observation mask (D,) as a mask of the inputs: on every observation of them,
    1 (kept) on the action's values."""
    mask = [float(v) for v in observation_mask]
    if len(mask) != layout.obs_dim:
        raise ValueError(f"mask: expected {layout.obs_dim} values, got {len(mask)}")
    out = mask * len(layout.observation_offsets) + [1.0] * layout.action_dim
    return tuple(out)


def expand_groups(layout: InputLayout, groups: Mapping[str, tuple[int, int]]) -> dict[str, Ranges]:
    """Observation groups (name -> [lo, hi)) as column ranges of the inputs: each group
    in every observation of them, and for ``observation_action`` the action as one more
    group (:data:`ACTION_GROUP`)."""
    out: dict[str, Ranges] = {
        name: tuple((offset + lo, offset + hi) for offset in layout.observation_offsets)
        for name, (lo, hi) in groups.items()
    }
    if layout.reads_actions:
        out[ACTION_GROUP] = ((layout.obs_dim, layout.size),)
    return out


__all__ = [
    "ACTION_GROUP",
    "INPUT_CODES",
    "InputLayout",
    "assemble",
    "expand_groups",
    "expand_mask",
    "layout_of",
    "trajectory_inputs",
]
