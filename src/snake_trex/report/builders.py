"""Build the thesis' tables from the stages' metrics (chapter 5): summaries and builders.

Pure functions over the metrics JSON written by ``evaluate-ranking``,
``evaluate-policy`` and ``rollout``; the ``make-tables`` / ``make-figures`` commands do
the reading and writing.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from snake_trex.evaluation.selection import AgentResult, Selection
from snake_trex.report.tables import (
    APPROACHES,
    DEMO_COLUMN,
    N_COLUMN,
    NDCG_COLUMN_NAMES,
    NET_COLUMN_NAMES,
    TABLE_SPECS,
    Cell,
    Table,
    TableSpec,
)

# --------------------------------------------------------------------------- statistics


@dataclass(frozen=True)
class Summary:
    """Summary statistics of one column as the thesis prints them (chapter 5)."""

    mean: float
    span: float
    max: float
    std: float


def summary_statistics(values: Sequence[float]) -> Summary:
    """Mean, span (max - min), max and population std (ddof=0) of ``values``.

    ``ddof=0`` because it, not ``ddof=1``, reproduces the Std rows of tables 5.3/5.4.
    """
    xs = [float(v) for v in values]
    if not xs:
        raise ValueError("summary of an empty column")
    if any(not math.isfinite(v) for v in xs):
        raise ValueError(f"non-finite value in {xs}")
    n = len(xs)
    mean = math.fsum(xs) / n
    var = math.fsum((x - mean) ** 2 for x in xs) / n
    return Summary(mean=mean, span=max(xs) - min(xs), max=max(xs), std=math.sqrt(var))


def summary_rows(values: Sequence[Cell], names: Sequence[str]) -> list[Cell]:
    """Summary cells ``names`` (any of Mean, Span, Max, Std) over the non-empty ``values``.

    Returns ``None`` cells when no value is present.
    """
    present = [v for v in values if v is not None]
    if not present:
        return [None for _ in names]
    s = summary_statistics(present)
    lookup = {"Mean": s.mean, "Span": s.span, "Max": s.max, "Std": s.std}
    try:
        return [lookup[n] for n in names]
    except KeyError as exc:
        raise ValueError(f"unknown summary statistic {exc.args[0]!r}") from None


# --------------------------------------------------------------------------- builders


def _check_approaches(data: Mapping[str, Any], what: str) -> None:
    unknown = sorted(set(data) - set(APPROACHES))
    if unknown:
        raise ValueError(f"{what}: unknown approach key(s) {unknown}; use {list(APPROACHES)}")


def _seed_table_pair(
    per_seed: Mapping[str, Mapping[int, float | None]],
    constants: Mapping[str, float],
    display: Mapping[str, str],
    seed_spec: TableSpec,
    summary_spec: TableSpec,
) -> tuple[Table, Table]:
    """Per-seed table (A.x) and its Mean/Span summary (5.x); constants fill their columns."""
    _check_approaches(per_seed, seed_spec.name)
    seeds = sorted({int(s) for values in per_seed.values() for s in values})
    if not seeds:
        raise ValueError(f"{seed_spec.name}: no seeds in the results")
    by_column: dict[str, list[Cell]] = {}
    for column in seed_spec.columns:
        if column in constants:
            by_column[column] = [float(constants[column])] * len(seeds)
    for key, column in display.items():
        values = per_seed.get(key, {})
        by_column[column] = [float(values[s]) if values.get(s) is not None else None for s in seeds]
    seed_rows = [
        (str(s), [by_column[c][i] for c in seed_spec.columns]) for i, s in enumerate(seeds)
    ]
    seed_table = Table(seed_spec.name, list(seed_spec.columns), seed_rows, seed_spec.label_header)
    summary_cells: dict[str, list[Cell]] = {}
    for column in summary_spec.columns:
        if column in constants:
            # Thesis convention: seed-independent columns repeat the value in the Span row.
            summary_cells[column] = [float(constants[column])] * 2
        else:
            summary_cells[column] = summary_rows(by_column[column], ("Mean", "Span"))
    summary_table = Table(
        summary_spec.name,
        list(summary_spec.columns),
        [
            (label, [summary_cells[c][i] for c in summary_spec.columns])
            for i, label in enumerate(("Mean", "Span"))
        ],
        summary_spec.label_header,
    )
    return summary_table, seed_table


def build_ndcg_tables(
    train: Mapping[str, Mapping[int, float]],
    test: Mapping[str, Mapping[int, float]],
    n_train: int,
    n_test: int,
    best: Mapping[int, float],
    worst: Mapping[int, float],
    random: Mapping[int, float],
) -> tuple[Table, Table, Table, Table]:
    """Tables 5.1, 5.2, A.4, A.5 (section 5.1) from per-approach, per-seed NDCG scores.

    ``train[approach][seed]`` is the NDCG on the ``n_train`` training trajectories,
    ``test[approach][seed]`` on the ``n_test`` extrapolation trajectories; ``best``,
    ``worst`` and ``random`` map a list length N to the NDCG of the identity ranking,
    of the reversed ranking and the mean over random permutations
    (the ``ranking`` stage computes all three, :mod:`snake_trex.evaluation.ranking`).
    """
    out: list[Table] = []
    for data, n, summary, seeds in (
        (train, n_train, "table_5_1", "table_A_4"),
        (test, n_test, "table_5_2", "table_A_5"),
    ):
        for what, mapping in (("best", best), ("worst", worst), ("random", random)):
            if n not in mapping:
                raise ValueError(f"{summary}: no {what} NDCG for N={n}")
        constants = {N_COLUMN: n, "Best": best[n], "Worst": worst[n], "Random": random[n]}
        out.extend(
            _seed_table_pair(
                data, constants, NDCG_COLUMN_NAMES, TABLE_SPECS[seeds], TABLE_SPECS[summary]
            )
        )
    t51, a4, t52, a5 = out
    return t51, t52, a4, a5


def build_correlation_tables(
    pearson: Mapping[str, Mapping[int, float]],
    spearman: Mapping[str, Mapping[int, float]],
    n_trajectories: int,
) -> tuple[Table, Table, Table, Table]:
    """Tables 5.5, 5.6, A.6, A.7 (section 5.3): per-seed Pearson/Spearman coefficients
    between the predicted and the ground-truth returns of ``n_trajectories`` trajectories."""
    constants = {N_COLUMN: n_trajectories}
    t55, a6 = _seed_table_pair(
        pearson, constants, NET_COLUMN_NAMES, TABLE_SPECS["table_A_6"], TABLE_SPECS["table_5_5"]
    )
    t56, a7 = _seed_table_pair(
        spearman, constants, NET_COLUMN_NAMES, TABLE_SPECS["table_A_7"], TABLE_SPECS["table_5_6"]
    )
    return t55, t56, a6, a7


def build_policy_tables(
    per_agent: Mapping[str, Sequence[tuple[float, float] | None]],
    demo_distance_mean: float,
    demo_distance_max: float,
    demo_power_mean: float,
    demo_power_max: float,
) -> tuple[Table, Table]:
    """Tables 5.3 (power efficiency) and 5.4 (distance) of section 5.2.

    ``per_agent[approach]`` lists ``(cumulative distance, cumulative power efficiency)``
    of one evaluation trajectory per agent ``a = 0, 1, ...`` (rows ``g_a``), or ``None``
    for an agent left out (e.g. by the 1 m selection of chapter 5): its cells stay empty
    and the summaries use the agents present. The demonstration column holds the mean and
    max over the training trajectories. Summary rows: Mean, Max and population Std.
    """
    _check_approaches(per_agent, "table_5_3/table_5_4")
    n_agents = max((len(v) for v in per_agent.values()), default=0)
    if n_agents == 0:
        raise ValueError("table_5_3/table_5_4: no agents in the results")
    agent_rows = tuple(f"g_{a}" for a in range(n_agents))
    tables: list[Table] = []
    for name, index, demo_mean, demo_max in (
        ("table_5_3", 1, demo_power_mean, demo_power_max),
        ("table_5_4", 0, demo_distance_mean, demo_distance_max),
    ):
        spec = TABLE_SPECS[name]
        by_column: dict[str, list[Cell]] = {
            DEMO_COLUMN: [None] * n_agents + [float(demo_mean), float(demo_max), None]
        }
        for key, column in NET_COLUMN_NAMES.items():
            agents = list(per_agent.get(key, ()))
            values: list[Cell] = [
                None if a >= len(agents) or agents[a] is None else float(agents[a][index])
                for a in range(n_agents)
            ]
            by_column[column] = values + summary_rows(values, ("Mean", "Max", "Std"))
        labels = (*agent_rows, "Mean", "Max", "Std")
        rows = [(label, [by_column[c][i] for c in spec.columns]) for i, label in enumerate(labels)]
        tables.append(Table(name, list(spec.columns), rows, spec.label_header))
    return tables[0], tables[1]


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


def build_ranking_tables(
    ranking: Mapping[str, Any], kept_nets: Mapping[str, Sequence[int]] | None = None
) -> list[Table]:
    """Tables 5.1, 5.2, 5.5, 5.6 and A.4-A.7 (in that order) from ``evaluate-ranking``'s
    output: the nets' NDCG (section 5.1) and correlations (section 5.3), of every net or
    only ``kept_nets`` (approach -> seeds; the others keep their rows, empty)."""
    ref = ranking["reference"]
    n_train, n_test = int(ref["train"]["n"]), int(ref["test"]["n"])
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
    return [t51, t52, t55, t56, a4, a5, a6, a7]


def build_all_tables(
    ranking: Mapping[str, Any],
    agents: Mapping[str, Mapping[int, AgentResult]],
    demos: DemonstrationStats,
    selection: Selection | None,
) -> list[Table]:
    """Tables 5.1-5.6 and A.4-A.7; with a ``selection``, only its kept nets and agents."""
    t51, t52, t55, t56, a4, a5, a6, a7 = build_ranking_tables(
        ranking, selection.kept_nets if selection else None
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
