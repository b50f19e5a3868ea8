"""Section 5's selection rule: keep only reward nets whose policy moved the snake >= 1 m.

"Note that only network are considered in the evaluation on where policy could be
learnt that made the agent move for at least one meter when run for 1000 timesteps."
Implemented per agent and per net: an agent is kept when its evaluation trajectory
travelled at least ``min_distance``; a net is kept when at least one agent trained on
it was kept. The rule applies to every table of chapter 5; the unfiltered results are
reported beside the filtered ones, so the selection's effect stays visible.

The rule, measured (beyond the thesis; ``repro/controls.md``): how many of an approach's
agents pass it (:func:`passed`), the pass rate with its Wilson score interval
(:func:`wilson_interval`), and how many agents one would have to train for the table to
print ``m`` that pass (:func:`agents_to_train`: the negative-binomial mean ``m / p``).
Pure functions, the page's section and verdict line as text included; reading the
metrics and writing the page is the stage command's (``repro audit-controls``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from statistics import NormalDist

from snake_trex.evaluation.intervals import Interval


@dataclass(frozen=True)
class AgentResult:
    """One agent's evaluation (section 5.2) and the reward net it was trained on."""

    approach: str
    agent: int
    net_seed: int
    distance: float
    power_reward: float
    ground_truth_return: float


@dataclass(frozen=True)
class Selection:
    kept_agents: dict[str, list[int]]
    removed_agents: dict[str, list[int]]
    kept_nets: dict[str, list[int]]
    removed_nets: dict[str, list[int]]

    def summary(self) -> dict[str, object]:
        return {
            "kept_agents": self.kept_agents,
            "removed_agents": self.removed_agents,
            "kept_nets": self.kept_nets,
            "removed_nets": self.removed_nets,
            "n_removed_agents": sum(len(v) for v in self.removed_agents.values()),
            "n_removed_nets": sum(len(v) for v in self.removed_nets.values()),
        }


def select(
    agents: Mapping[str, Mapping[int, AgentResult]],
    net_seeds: Mapping[str, list[int]],
    min_distance: float,
) -> Selection:
    """Apply the >= ``min_distance`` rule to agents and, through them, to reward nets.

    A net that no agent was trained on is kept (the rule cannot judge it).
    """
    kept_agents: dict[str, list[int]] = {}
    removed_agents: dict[str, list[int]] = {}
    kept_nets: dict[str, list[int]] = {}
    removed_nets: dict[str, list[int]] = {}
    for approach, seeds in net_seeds.items():
        results = agents.get(approach, {})
        kept = sorted(a for a, r in results.items() if r.distance >= min_distance)
        kept_agents[approach] = kept
        removed_agents[approach] = sorted(set(results) - set(kept))
        judged = {r.net_seed for r in results.values()}
        good = {results[a].net_seed for a in kept}
        kept_nets[approach] = sorted(s for s in seeds if s in good or s not in judged)
        removed_nets[approach] = sorted(s for s in seeds if s in judged and s not in good)
    return Selection(kept_agents, removed_agents, kept_nets, removed_nets)


def passed(distances: Sequence[float], min_distance: float) -> int:
    """How many agents' distances (each an agent's mean over its evaluation episodes) are
    at least ``min_distance``: section 5's rule, as :func:`select` applies it."""
    return sum(1 for d in distances if d >= min_distance)


def _check_confidence(confidence: float) -> float:
    if isinstance(confidence, bool) or not isinstance(confidence, int | float):
        raise ValueError(f"confidence: must be a number in (0, 1), got {confidence!r}")
    if not 0.0 < float(confidence) < 1.0:  # NaN fails too
        raise ValueError(f"confidence: must lie in (0, 1), got {confidence!r}")
    return float(confidence)


def wilson_interval(k: int, n: int, confidence: float) -> Interval:
    """The pass rate ``k / n`` with its Wilson score interval at ``confidence`` (Wilson
    1927; Brown, Cai & DasGupta 2001, eq. 4): with ``z`` the normal quantile of
    ``1 - (1 - confidence) / 2``, centre ``(p + z²/2n) / (1 + z²/n)`` and half-width
    ``z / (1 + z²/n) · sqrt(p (1 - p) / n + z² / 4n²)``. Unlike the Wald interval it
    stays inside [0, 1] and is not a point at ``k = 0`` or ``k = n``; its bounds there are
    exactly 0 and 1. ValueError unless ``0 <= k <= n``, ``n >= 1`` and ``0 < confidence < 1``.
    """
    confidence = _check_confidence(confidence)
    for name, value in (("k", k), ("n", n)):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{name}: must be an integer, got {value!r}")
    if n < 1 or not 0 <= k <= n:
        raise ValueError(f"need 0 <= k <= n and n >= 1, got k={k}, n={n}")
    z = NormalDist().inv_cdf(1.0 - (1.0 - confidence) / 2.0)
    p = k / n
    z2n = z * z / n
    centre = (p + z2n / 2.0) / (1.0 + z2n)
    half = z / (1.0 + z2n) * math.sqrt(p * (1.0 - p) / n + z2n / (4.0 * n))
    low = 0.0 if k == 0 else max(0.0, centre - half)
    high = 1.0 if k == n else min(1.0, centre + half)
    return Interval(point=p, low=low, high=high)


def agents_to_train(printed: int, rate: Interval) -> Interval:
    """How many agents one trains, on average, until ``printed`` of them pass when each
    passes with probability ``rate.point``: the negative-binomial mean ``printed / p``,
    with the interval ``printed / rate.high .. printed / rate.low`` of the rate's bounds.
    A rate (or bound) of 0 gives ``math.inf``: no number of agents is enough to expect
    ``printed`` passes. ValueError unless ``printed >= 1`` and ``0 <= low <= point <=
    high <= 1``."""
    if isinstance(printed, bool) or not isinstance(printed, int) or printed < 1:
        raise ValueError(f"printed: must be an integer >= 1, got {printed!r}")
    if not 0.0 <= rate.low <= rate.point <= rate.high <= 1.0:  # NaN fails too
        raise ValueError(f"rate: need 0 <= low <= point <= high <= 1, got {rate}")

    def trials(p: float) -> float:
        return math.inf if p == 0.0 else printed / p

    return Interval(point=trials(rate.point), low=trials(rate.high), high=trials(rate.low))


@dataclass(frozen=True)
class PassRate:
    """Section 5's rule over one approach's agents under one evaluation protocol."""

    approach: str
    protocol: str
    passed: int
    n: int
    rate: Interval  # k / n with its Wilson interval
    printed: int | None  # agents the thesis' table prints for the approach (None: not in it)
    to_train: Interval | None  # agents to train to print ``printed`` that pass


def pass_rates(
    distances: Mapping[str, Mapping[str, Sequence[float]]],
    printed: Mapping[str, int],
    min_distance: float,
    confidence: float,
) -> list[PassRate]:
    """:class:`PassRate` of every protocol and approach of ``distances[protocol][approach]``
    (each agent's mean distance), in their order; ``printed[approach]``: the agents the
    thesis' table prints for it (an approach it does not print gets no agents to train).
    ValueError naming an approach without agents or with a printed count below 1."""
    out = []
    for protocol, by_approach in distances.items():
        for approach, values in by_approach.items():
            if not values:
                raise ValueError(f"{approach} ({protocol}): no agents")
            k, n = passed(values, min_distance), len(values)
            rate = wilson_interval(k, n, confidence)
            m = printed.get(approach)
            if m is not None and m < 1:
                raise ValueError(f"{approach}: the printed table shows {m} agents of it")
            to_train = None if m is None else agents_to_train(m, rate)
            out.append(PassRate(approach, protocol, k, n, rate, m, to_train))
    return out


def _count(value: float) -> str:
    """An expected number of agents: one decimal, or ∞ (no finite number suffices)."""
    return "∞" if math.isinf(value) else f"{value:.1f}"


def _percent(confidence: float) -> str:
    return f"{100 * confidence:g} %"


SUMMARY_PREFIX = "Section 5's rule ("
"""How :func:`selection_summary`'s line starts (the README's generated sentence finds it)."""


def _to_train(r: PassRate) -> str:
    t = r.to_train
    return (
        "not printed" if t is None else f"{_count(t.point)} ({_count(t.low)} .. {_count(t.high)})"
    )


def selection_summary(rates: Sequence[PassRate], min_distance: float, confidence: float) -> str:
    """One line of the verdict paragraph: per protocol and approach, the agents passing
    section 5's rule and the agents to train to print the table's count that pass."""
    counts = sorted({r.printed for r in rates if r.printed is not None})
    printed = str(counts[0]) if len(counts) == 1 else "its printed count of"
    clauses = []
    for protocol in dict.fromkeys(r.protocol for r in rates):
        chosen = [r for r in rates if r.protocol == protocol]
        clauses.append(
            f"{protocol}: "
            + "; ".join(f"{r.approach} {r.passed} of {r.n}, {_to_train(r)}" for r in chosen)
            + "."
        )
    return (
        f"{SUMMARY_PREFIX}distance >= {min_distance:g} m) per approach: the agents passing "
        f"of those trained, and how many one would train on average to print table 5.4's "
        f"{printed} passing agents ({_percent(confidence)} interval from the Wilson bounds of "
        "the pass rate). " + " ".join(clauses)
    )


def render_selection(
    rates: Sequence[PassRate], min_distance: float, confidence: float, evaluation_seeds: int
) -> str:
    """Markdown: section 5's selection rule, measured (per approach and protocol: the
    agents passing, the pass rate's Wilson interval, the agents to train)."""
    pct = _percent(confidence)
    lines = [
        "## Section 5's selection rule, measured",
        "",
        'The thesis keeps only "networks where a policy could be learnt that made the agent '
        'move for at least one meter when run for 1000 timesteps" (chapter 5). Here an agent '
        f"passes when its distance, the mean over its {evaluation_seeds} evaluation episodes "
        f"(`policy.evaluation_seeds`), is at least `policy.min_distance` = {min_distance:g} m, "
        f"under each protocol. Pass rate: k / n with its {pct} Wilson score interval "
        "(`selection.confidence`). Printed: the agents table 5.4 prints for the approach, "
        "every one of them passing. Agents to train: how many one would train on average "
        "until that many pass, printed / rate (the negative-binomial mean), with the "
        "interval printed / high .. printed / low of the rate's bounds; ∞ where the rate or "
        "its lower bound is 0 (at that rate no number of agents is expected to be enough).",
        "",
        f"| approach | protocol | passing | agents | pass rate | {pct} interval | printed | "
        f"agents to train | {pct} interval |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in rates:
        t = r.to_train
        train = ("", "") if t is None else (_count(t.point), f"{_count(t.low)} .. {_count(t.high)}")
        lines.append(
            f"| {r.approach} | {r.protocol} | {r.passed} | {r.n} | {r.rate.point:.3f} | "
            f"{r.rate.low:.3f} .. {r.rate.high:.3f} | "
            f"{'not printed' if r.printed is None else r.printed} | {train[0]} | {train[1]} |"
        )
    return "\n".join(lines) + "\n"
