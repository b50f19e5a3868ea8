"""Which inputs does R̂ reward? An occlusion attribution of r̂ to the snake's input groups
(issue 20 (g), docs/rl.md "Study 2").

For a net's per-state reward r̂ and a set of states S, group G is *occluded* by setting its
inputs to their mean over the training demonstrations' states (the baseline b):
S_G = S with S[:, G] := b[G]. Two numbers per group:

* ``share``: mean |r̂(s) - r̂(s_G)| over S, as a share of the sum over groups: how much
  of r̂'s response on S goes through G;
* ``explained`` (agent states A against the demonstrations' states D): the fraction of
  the agent's advantage Δ = mean r̂(A) - mean r̂(D) that vanishes when G is occluded in
  both, (Δ - Δ_G) / Δ. A group with ``explained`` near 1 is the one an agent exploits.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

SNAKE_GROUPS: dict[str, tuple[int, int]] = {
    "joint_angles": (0, 8),
    "joint_speeds": (8, 16),
    "heading": (16, 17),
    "head_velocity": (17, 18),
    "servo_forces": (18, 26),
    "target_velocity": (26, 27),
}
"""The snake's observation (snake_trex.envs.snake: ``_observation``) by input group."""

Scorer = Callable[[np.ndarray], np.ndarray]
"""Per-state r̂ of a (N, 27) array, shape (N,)."""


def occlude(states: np.ndarray, group: tuple[int, int], baseline: np.ndarray) -> np.ndarray:
    """A copy of ``states`` with the group's columns set to ``baseline``'s."""
    lo, hi = group
    out = np.array(states, dtype=np.float32, copy=True)
    out[:, lo:hi] = baseline[lo:hi]
    return out


@dataclass(frozen=True)
class GroupAttribution:
    group: str
    share: float
    mean_change: float  # mean r̂(s) - r̂(s_G): what G adds on average
    explained: float  # (Δ - Δ_G) / Δ; NaN on the demonstrations themselves


def attribute(
    score: Scorer,
    states: np.ndarray,
    demonstrations: np.ndarray,
    groups: Mapping[str, tuple[int, int]] = SNAKE_GROUPS,
) -> list[GroupAttribution]:
    """Every group's attribution on ``states`` (module docstring); ``states`` may be the
    demonstrations themselves, where ``explained`` is NaN (there is no advantage)."""
    if states.ndim != 2 or demonstrations.ndim != 2 or len(demonstrations) == 0:
        raise ValueError("states and demonstrations must be non-empty (N, obs_dim) arrays")
    baseline = demonstrations.mean(axis=0, dtype=np.float64)  # float32 sums drift (200k rows)
    r = np.asarray(score(states), float)
    r_demo = np.asarray(score(demonstrations), float)
    advantage = r.mean() - r_demo.mean()
    same = states is demonstrations
    changes = {}
    explained = {}
    for name, group in groups.items():
        r_g = np.asarray(score(occlude(states, group, baseline)), float)
        changes[name] = r - r_g
        if same:
            explained[name] = float("nan")
        else:
            r_demo_g = np.asarray(score(occlude(demonstrations, group, baseline)), float)
            without = r_g.mean() - r_demo_g.mean()
            explained[name] = (advantage - without) / advantage if advantage else float("nan")
    magnitude = {n: float(np.abs(c).mean()) for n, c in changes.items()}
    total = sum(magnitude.values())
    return [
        GroupAttribution(
            n,
            magnitude[n] / total if total else float("nan"),
            float(changes[n].mean()),
            float(explained[n]),
        )
        for n in groups
    ]


ATTRIBUTION_COLUMNS = ("net", "states", "group", "share", "mean_change", "explained")


def format_attribution(rows: Mapping[tuple[str, str], list[GroupAttribution]]) -> str:
    """CSV text, one row per (net, state set) and group."""
    lines = [",".join(ATTRIBUTION_COLUMNS)]
    for (net, states), groups in rows.items():
        for g in groups:
            lines.append(
                f"{net},{states},{g.group},{g.share:.6g},{g.mean_change:.6g},{g.explained:.6g}"
            )
    return "\n".join(lines) + "\n"
