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

A net reading more than the observation (``reward_net.inputs``, issue 28) is attributed
over its own inputs: each group is occluded in every observation of them (both of a
transition (s, s')), and a net reading the action has the action as one more group
(:func:`snake_trex.preference.reward_inputs.expand_groups`). A group is one column
range ``(lo, hi)`` or several.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from snake_trex.envs.input_groups import SNAKE_GROUPS  # re-exported: the attribution's groups

Scorer = Callable[[np.ndarray], np.ndarray]
"""Per-step r̂ of a (N, F) array of the net's inputs, shape (N,)."""

Group = tuple[int, int] | tuple[tuple[int, int], ...]
"""Columns of one group: a half-open range ``(lo, hi)``, or several."""


def _ranges(group: Group) -> tuple[tuple[int, int], ...]:
    if len(group) == 2 and all(isinstance(v, int | np.integer) for v in group):
        return (group,)  # type: ignore[return-value]
    return tuple(group)  # type: ignore[arg-type]


def occlude(states: np.ndarray, group: Group, baseline: np.ndarray) -> np.ndarray:
    """A copy of ``states`` with the group's columns set to ``baseline``'s."""
    out = np.array(states, dtype=np.float32, copy=True)
    for lo, hi in _ranges(group):
        out[:, lo:hi] = baseline[lo:hi]
    return out


@dataclass(frozen=True)
class GroupAttribution:
    group: str
    share: float
    mean_change: float  # mean r̂(s) - r̂(s_G): what G adds on average
    explained: float  # (Δ - Δ_G) / Δ; NaN on the demonstrations themselves


@dataclass(frozen=True)
class Reference:
    """What :func:`attribute` needs of the demonstrations, computed once per net: the
    occlusion baseline and the mean r̂ of the demonstrations, plain and per occluded group."""

    baseline: np.ndarray
    mean: float
    occluded_mean: Mapping[str, float]


def reference(
    score: Scorer, demonstrations: np.ndarray, groups: Mapping[str, Group] = SNAKE_GROUPS
) -> Reference:
    """The demonstrations' side of the attribution (module docstring)."""
    if demonstrations.ndim != 2 or len(demonstrations) == 0:
        raise ValueError("states and demonstrations must be non-empty (N, F) arrays")
    baseline = demonstrations.mean(axis=0, dtype=np.float64)  # float32 sums drift (200k rows)
    return Reference(
        baseline,
        float(np.asarray(score(demonstrations), float).mean()),
        {
            name: float(np.asarray(score(occlude(demonstrations, g, baseline)), float).mean())
            for name, g in groups.items()
        },
    )


def attribute(
    score: Scorer,
    states: np.ndarray,
    demonstrations: np.ndarray | Reference,
    groups: Mapping[str, Group] = SNAKE_GROUPS,
    on_demonstrations: bool | None = None,
) -> list[GroupAttribution]:
    """Every group's attribution on ``states`` (module docstring), against the
    demonstrations or their precomputed :func:`reference`. On the demonstrations
    themselves (``on_demonstrations``, by default: ``states is demonstrations``)
    ``explained`` is NaN: there is no advantage."""
    if on_demonstrations is None:
        on_demonstrations = states is demonstrations
    ref = (
        demonstrations
        if isinstance(demonstrations, Reference)
        else reference(score, demonstrations, groups)
    )
    if states.ndim != 2:
        raise ValueError("states and demonstrations must be non-empty (N, F) arrays")
    r = np.asarray(score(states), float)
    advantage = r.mean() - ref.mean
    changes = {}
    explained = {}
    for name, group in groups.items():
        r_g = np.asarray(score(occlude(states, group, ref.baseline)), float)
        changes[name] = r - r_g
        if on_demonstrations:
            explained[name] = float("nan")
        else:
            without = r_g.mean() - ref.occluded_mean[name]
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
