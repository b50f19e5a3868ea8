"""The calibration report's numbers: agent rows, demonstrations, goal verdicts, rankings.

Pure functions on the records one task's metric files hold (read by
:mod:`~snake_trex.report.calibration_files`): one row per agent (:func:`agent_rows`), the
true return of the training demonstrations (:func:`demonstration_summary`), the goal's
verdict per setting (:func:`goal_verdict`: T-REX beats the best demonstration, docs/
calibration.md) and how the reward nets rank the demonstrations (:func:`ranking_rows`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

SETTING_ORDER = ("trex", "thesis")
"""Settings in report order; any other setting follows, sorted by name."""

GOAL_SETTING = "trex"
"""The setting the goal is stated for (T-REX's recipe)."""

GOAL_MIN_ABOVE = 3
"""The goal: at least this many agents above the best training demonstration."""

LAST_EPISODES = 10
"""Learned return at the end of training: mean over this many last curve rows."""


@dataclass(frozen=True)
class AgentMetrics:
    """The two protocol summaries of one agent's evaluate-policy file."""

    setting: str
    approach: str
    agent: int
    mean_action: Mapping[str, float]
    sampled: Mapping[str, float]


@dataclass(frozen=True)
class ControlMetrics:
    """The two protocol summaries of one control's evaluate-policy file."""

    kind: str
    mean_action: Mapping[str, float]
    sampled: Mapping[str, float]

    def to_dict(self) -> dict[str, float]:
        return {
            "true_return_mean_action": self.mean_action["ground_truth_return_mean"],
            "true_return_sampled": self.sampled["ground_truth_return_mean"],
            "distance_mean_action": self.mean_action["distance_mean"],
            "distance_sampled": self.sampled["distance_mean"],
        }


@dataclass(frozen=True)
class AgentRow:
    """One agent's results (returns and distances: means over the evaluation seeds)."""

    task: str
    setting: str
    approach: str
    agent: int
    true_return_mean_action: float
    true_return_sampled: float
    distance_mean_action: float
    distance_sampled: float
    learned_return_end: float

    @property
    def label(self) -> str:
        return f"{self.setting}/{self.approach}_{self.agent}"


@dataclass(frozen=True)
class DemonstrationSummary:
    """Best and mean true return of the training demonstrations and of all of them."""

    n_train: int
    n_all: int
    train_best: float
    train_mean: float
    all_best: float
    all_mean: float

    def to_dict(self) -> dict[str, float | int]:
        return asdict(self)


@dataclass(frozen=True)
class GoalVerdict:
    """The goal for one setting: ``min_above`` agents above the best training
    demonstration's true return, and every agent above the untrained control."""

    setting: str
    n_agents: int
    n_above_best_demo: int
    all_above_untrained: bool
    best_demo: float
    untrained_return: float
    min_above: int
    passed: bool | None
    """None while an agent of the setting has not run (no verdict on part of it)."""
    below_untrained: tuple[str, ...] = field(default=())
    not_run: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["below_untrained"] = list(self.below_untrained)
        d["not_run"] = list(self.not_run)
        return d


@dataclass(frozen=True)
class RankingRow:
    """How one setting's nets of one approach rank the demonstrations (means over nets;
    NaN for a metric the ranking file does not hold: NDCG and Kendall's τ came later)."""

    setting: str
    approach: str
    n_nets: int
    spearman_train: float
    spearman_test: float
    test_above_train: float
    ndcg_train: float = math.nan
    ndcg_test: float = math.nan
    kendall_train: float = math.nan
    kendall_test: float = math.nan

    def to_dict(self) -> dict[str, Any]:
        """JSON-friendly: a metric the file does not hold is None."""
        return {
            k: None if isinstance(v, float) and math.isnan(v) else v
            for k, v in asdict(self).items()
        }


@dataclass(frozen=True)
class TaskInputs:
    """Everything one task's report reads, as loaded by ``load_task``
    (:mod:`snake_trex.report.calibration_files`)."""

    timesteps: Sequence[float]
    returns: Sequence[float]
    agents: Sequence[AgentMetrics]
    learned_returns: Mapping[tuple[str, str, int], Sequence[float]]
    controls: Mapping[str, ControlMetrics]
    rankings: Mapping[str, Mapping[str, Sequence[Mapping[str, Any]]]] = field(default_factory=dict)
    """setting -> approach -> one ``evaluate-ranking`` record per net."""


def _mean(values: Sequence[float]) -> float:
    return math.fsum(values) / len(values) if values else math.nan


def setting_key(setting: str) -> tuple[int, str]:
    """Sort key of a setting: :data:`SETTING_ORDER` first, then by name."""
    if setting in SETTING_ORDER:
        return (SETTING_ORDER.index(setting), "")
    return (len(SETTING_ORDER), setting)


def learned_return_end(learned: Sequence[float], last: int = LAST_EPISODES) -> float:
    """Mean learned return Σ r̂ of the last ``last`` episodes (NaN without episodes)."""
    return _mean([float(v) for v in list(learned)[-last:]])


def agent_rows(
    task: str,
    agents: Iterable[AgentMetrics],
    learned_returns: Mapping[tuple[str, str, int], Sequence[float]],
) -> list[AgentRow]:
    """One row per agent, ordered by setting, approach and agent.

    ``learned_returns`` maps ``(setting, approach, agent)`` to the learning curve's
    ``learned_return`` column; an agent without one gets NaN.
    """
    rows = []
    for a in agents:
        learned = learned_returns.get((a.setting, a.approach, a.agent), ())
        rows.append(
            AgentRow(
                task=task,
                setting=a.setting,
                approach=a.approach,
                agent=a.agent,
                true_return_mean_action=float(a.mean_action["ground_truth_return_mean"]),
                true_return_sampled=float(a.sampled["ground_truth_return_mean"]),
                distance_mean_action=float(a.mean_action["distance_mean"]),
                distance_sampled=float(a.sampled["distance_mean"]),
                learned_return_end=learned_return_end(learned),
            )
        )
    return sorted(rows, key=lambda r: (setting_key(r.setting), r.approach, r.agent))


def demonstration_summary(
    returns: Sequence[float], n_train: int, timesteps: Sequence[float] | None = None
) -> DemonstrationSummary:
    """Best and mean true return of the first ``n_train`` demonstrations by timestep.

    ``returns`` are in checkpoint order; with ``timesteps`` they are ordered by them
    first (a stable sort). ValueError if there are fewer than ``n_train`` of them.
    """
    values = [float(r) for r in returns]
    if timesteps is not None:
        if len(timesteps) != len(values):
            raise ValueError(f"{len(timesteps)} timesteps for {len(values)} returns")
        order = sorted(range(len(values)), key=lambda i: timesteps[i])
        values = [values[i] for i in order]
    if n_train < 1 or n_train > len(values):
        raise ValueError(f"n_train = {n_train}, but there are {len(values)} demonstrations")
    train = values[:n_train]
    return DemonstrationSummary(
        n_train=n_train,
        n_all=len(values),
        train_best=max(train),
        train_mean=_mean(train),
        all_best=max(values),
        all_mean=_mean(values),
    )


def goal_verdict(
    rows: Iterable[AgentRow],
    best_demo: float,
    untrained_return: float,
    setting: str = GOAL_SETTING,
    min_above: int = GOAL_MIN_ABOVE,
    not_run: Sequence[str] = (),
) -> GoalVerdict:
    """The goal for ``setting`` on the mean-action true return (strict comparisons); no
    verdict (None) without agents or while the agents ``not_run`` (labels) are missing."""
    mine = [r for r in rows if r.setting == setting]
    above = [r for r in mine if r.true_return_mean_action > best_demo]
    below = [r for r in mine if not r.true_return_mean_action > untrained_return]
    all_above = not below
    passed = None if not mine or not_run else len(above) >= min_above and all_above
    return GoalVerdict(
        setting=setting,
        n_agents=len(mine),
        n_above_best_demo=len(above),
        all_above_untrained=all_above,
        best_demo=best_demo,
        untrained_return=untrained_return,
        min_above=min_above,
        passed=passed,
        below_untrained=tuple(r.label for r in below),
        not_run=tuple(not_run),
    )


OPTIONAL_RANKING_KEYS = ("ndcg_train", "ndcg_test", "kendall_train", "kendall_test")
"""Ranking metrics a net's record may lack (files written before they were added)."""


def _held(nets: Sequence[Mapping[str, Any]], key: str) -> float:
    """Mean of ``key`` over the nets, NaN unless every net's record holds it."""
    if not nets or any(key not in n for n in nets):
        return math.nan
    return _mean([float(n[key]) for n in nets])


def ranking_rows(
    rankings: Mapping[str, Mapping[str, Sequence[Mapping[str, Any]]]], n_train: int
) -> list[RankingRow]:
    """Per setting and approach: Spearman of ĝ with the true return on the training and
    the extrapolation demonstrations, and the fraction of extrapolation demonstrations
    whose ĝ exceeds the best training demonstration's (does R̂ extrapolate upwards?)."""
    rows = []
    for setting in sorted(rankings, key=setting_key):
        for approach in sorted(rankings[setting]):
            nets = rankings[setting][approach]
            above = []
            for net in nets:
                g = list(net["predicted_returns"])
                above.append(_mean([float(x > max(g[:n_train])) for x in g[n_train:]]))
            rows.append(
                RankingRow(
                    setting=setting,
                    approach=approach,
                    n_nets=len(nets),
                    spearman_train=_mean([float(n["spearman_train"]) for n in nets]),
                    spearman_test=_mean([float(n["spearman_test"]) for n in nets]),
                    test_above_train=_mean(above),
                    **{key: _held(nets, key) for key in OPTIONAL_RANKING_KEYS},
                )
            )
    return rows
