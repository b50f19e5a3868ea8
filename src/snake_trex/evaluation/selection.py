"""Section 5's selection rule: keep only reward nets whose policy moved the snake >= 1 m.

"Note that only network are considered in the evaluation on where policy could be
learnt that made the agent move for at least one meter when run for 1000 timesteps."
Implemented per agent and per net: an agent is kept when its evaluation trajectory
travelled at least ``min_distance``; a net is kept when at least one agent trained on
it was kept. The rule applies to every table of chapter 5; the unfiltered results are
reported beside the filtered ones, so the selection's effect stays visible.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass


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
