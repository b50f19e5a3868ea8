"""Turn the stages' metrics into the thesis' tables and figures (chapter 5).

Pure functions over the metrics JSON written by ``evaluate-ranking``,
``evaluate-policy`` and ``rollout``; the ``make-tables`` / ``make-figures`` commands do
the reading and writing.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from snake_trex.evaluation.selection import AgentResult, Selection
from snake_trex.report.tables import (
    Table,
    build_correlation_tables,
    build_ndcg_tables,
    build_policy_tables,
)


@dataclass(frozen=True)
class DemonstrationStats:
    """Means and maxima of the training demonstrations (dotted lines of figure 5.4)."""

    distance_mean: float
    distance_max: float
    power_mean: float
    power_max: float

    @classmethod
    def from_summary(
        cls, summary: Mapping[str, Sequence[float]], n_train: int
    ) -> DemonstrationStats:
        order = np.argsort(summary["timestep"], kind="stable")[:n_train]
        distance = np.asarray(summary["distance"], dtype=float)[order]
        power = np.asarray(summary["power_reward"], dtype=float)[order]
        return cls(
            float(distance.mean()), float(distance.max()), float(power.mean()), float(power.max())
        )


def _per_seed(
    ranking: Mapping[str, Any], key: str, kept: Mapping[str, Sequence[int]] | None
) -> dict[str, dict[int, float | None]]:
    """approach -> seed -> value; a net the selection removed keeps its row, empty."""
    out: dict[str, dict[int, float | None]] = {}
    for approach, nets in ranking["nets"].items():
        out[approach] = {
            int(seed): float(values[key])
            if kept is None or int(seed) in kept.get(approach, ())
            else None
            for seed, values in nets.items()
        }
    return out


def build_all_tables(
    ranking: Mapping[str, Any],
    agents: Mapping[str, Mapping[int, AgentResult]],
    demos: DemonstrationStats,
    selection: Selection | None,
) -> list[Table]:
    """Tables 5.1-5.6 and A.4-A.7; with a ``selection``, only its kept nets and agents."""
    ref = ranking["reference"]
    n_train, n_test = int(ref["train"]["n"]), int(ref["test"]["n"])
    kept_nets = selection.kept_nets if selection else None
    by_n = {n_train: ref["train"], n_test: ref["test"]}
    t51, t52, a4, a5 = build_ndcg_tables(
        _per_seed(ranking, "ndcg_train", kept_nets),
        _per_seed(ranking, "ndcg_test", kept_nets),
        n_train,
        n_test,
        best={n: r["best"] for n, r in by_n.items()},
        worst={n: r["worst"] for n, r in by_n.items()},
        random={n: r["random_mean"] for n, r in by_n.items()},
    )
    t55, t56, a6, a7 = build_correlation_tables(
        _per_seed(ranking, "pearson_train", kept_nets),
        _per_seed(ranking, "spearman_train", kept_nets),
        n_train,
    )
    per_agent: dict[str, list[tuple[float, float] | None]] = {}
    for approach, results in agents.items():
        kept = set(selection.kept_agents.get(approach, ())) if selection else set(results)
        n = max(results, default=-1) + 1
        per_agent[approach] = [
            (results[a].distance, results[a].power_reward) if a in results and a in kept else None
            for a in range(n)
        ]
    t53, t54 = build_policy_tables(
        per_agent, demos.distance_mean, demos.distance_max, demos.power_mean, demos.power_max
    )
    return [t51, t52, t53, t54, t55, t56, a4, a5, a6, a7]
