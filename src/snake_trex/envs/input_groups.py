"""The snake's 27 observation values by input group (section 2.4.1), without MuJoCo.

One table for the two users of the groups (issue 20 (g)): the occlusion attribution of r̂
(:mod:`snake_trex.evaluation.attribution`) and the input mask of a PrefNet trained
without some groups (``reward_net.masked_inputs``, :meth:`PrefNet.set_input_mask
<snake_trex.preference.prefnet.PrefNet.set_input_mask>`). The index ranges follow the
order in which :class:`snake_trex.envs.snake.PlanarSnakeEnv` builds its observation
(``_observation``; tested). Parameter validation imports this module, so it imports
nothing.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

SNAKE_GROUPS: dict[str, tuple[int, int]] = {
    "joint_angles": (0, 8),
    "joint_speeds": (8, 16),
    "heading": (16, 17),
    "head_velocity": (17, 18),
    "servo_forces": (18, 26),
    "target_velocity": (26, 27),
}
"""Group name -> half-open index range [lo, hi) of the snake's observation."""

SNAKE_OBS_DIM = 27
"""Size of the snake's observation, the end of the last group."""


def check_group_names(names: Sequence[str]) -> None:
    """ValueError unless ``names`` are distinct names of :data:`SNAKE_GROUPS`."""
    unknown = [n for n in names if n not in SNAKE_GROUPS]
    if unknown:
        raise ValueError(
            f"unknown input group(s) {unknown}; the snake's groups are {list(SNAKE_GROUPS)}"
        )
    if len(set(names)) != len(names):
        raise ValueError(f"entries must be distinct, got {list(names)}")


def input_mask(masked: Iterable[str]) -> tuple[float, ...]:
    """The snake's input mask without the ``masked`` groups: 1.0 = kept, 0.0 = masked."""
    names = list(masked)
    check_group_names(names)
    mask = [1.0] * SNAKE_OBS_DIM
    for name in names:
        lo, hi = SNAKE_GROUPS[name]
        mask[lo:hi] = [0.0] * (hi - lo)
    return tuple(mask)
