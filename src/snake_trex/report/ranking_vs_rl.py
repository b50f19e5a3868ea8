"""Does ranking quality predict RL success? (issue 28, item 5; beyond the thesis, which
judges its approaches mostly by how their nets rank the demonstrations, sections 5.1 and
5.3, and only then by the agents trained on them, section 5.2).

Pure functions over one record per **arm**: one approach of one setting of one task, i.e.
the reward nets of that approach and the agents trained on them (an arm of the
calibration report, :mod:`~snake_trex.report.calibration_question`). Per arm
(:func:`arm_row`): the nets' Spearman, NDCG and, where the ranking file holds it,
Kendall's τ on the extrapolation (test) demonstrations, as the mean and the range over the
nets, beside the fraction of its agents that pass the task's criterion (a calibration
task: true return with the mean action above the best training demonstration's, the
goal's comparison; the snake: study 2's walking criterion). :func:`correlations` gives the
rank correlation across arms where it means something (:data:`MIN_ARMS`). The I/O is
:mod:`~snake_trex.report.ranking_vs_rl_files`, the table and the figure
:mod:`~snake_trex.report.ranking_vs_rl_render`.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from snake_trex.report.calibration_summary import setting_key

CRITERIA = {
    "above_best_demo": "its true return with the mean action is above the best training "
    "demonstration's (strictly; the goal's comparison)",
    "walks": "it walks: study 2's criterion, with the mean action it moves at least "
    "policy.min_distance and its true return is above the untrained control's mean + 3 std",
}
"""What an agent must do to pass, by criterion key."""

METRICS = ("spearman", "ndcg", "kendall")
"""The ranking metrics on the extrapolation demonstrations (``<metric>_test``)."""

MIN_ARMS = 5
"""The fewest arms a rank correlation across arms is given for: below 5 an exact
two-sided permutation test of Spearman's ρ cannot reach 5 % (n = 4: the smallest p is
2/4! = 0.083; n = 5: 2/5! = 0.017), so a ρ of fewer arms says nothing."""


@dataclass(frozen=True)
class ArmInputs:
    """One arm as read: its nets' test metrics (one value per net, seed order) and the
    outcome of its agents."""

    task: str
    setting: str
    approach: str
    spearman: tuple[float, ...]
    ndcg: tuple[float, ...]
    kendall: tuple[float, ...] | None
    """None when a net's ranking record has no ``kendall_test`` (files before it)."""
    n_agents: int
    n_passing: int
    criterion: str
    """A key of :data:`CRITERIA`."""


@dataclass(frozen=True)
class WalkingThreshold:
    """What a ``walks`` criterion was judged against, as read: ``policy.min_distance`` and
    the untrained control whose mean-action episodes give the true-return threshold
    (``mean + k std``); the page names it (study 2 pooled one untrained agent per PPO seed
    of its agents, the main pipeline has one)."""

    min_distance: float
    control: str
    """The control's evaluation file, as given to the command."""
    seed: int
    """The control's PPO seed (its file's ``agent``)."""
    log_std_init: float
    n_episodes: int
    mean: float
    std: float
    k: float

    @property
    def threshold(self) -> float:
        """The true return an agent must exceed."""
        return self.mean + self.k * self.std


@dataclass(frozen=True)
class Spread:
    """Mean and range of one metric over an arm's nets."""

    mean: float
    low: float
    high: float


def spread(values: Sequence[float]) -> Spread:
    """Mean, minimum and maximum of ``values``; ValueError if there are none or one is
    not finite."""
    if not values:
        raise ValueError("no values")
    if not all(math.isfinite(v) for v in values):
        raise ValueError(f"not finite: {list(values)}")
    return Spread(math.fsum(values) / len(values), min(values), max(values))


@dataclass(frozen=True)
class Row:
    """One arm's row of the table."""

    task: str
    setting: str
    approach: str
    n_nets: int
    spearman: Spread
    ndcg: Spread
    kendall: Spread | None
    n_agents: int
    n_passing: int
    criterion: str

    @property
    def fraction(self) -> float:
        """The fraction of the arm's agents that pass its criterion."""
        return self.n_passing / self.n_agents

    def metric(self, name: str) -> Spread | None:
        return {"spearman": self.spearman, "ndcg": self.ndcg, "kendall": self.kendall}[name]


def arm_row(arm: ArmInputs) -> Row:
    """The arm's row; ValueError (naming the arm) for no nets, nets of unequal counts
    across metrics, no agents, more passing agents than agents or an unknown criterion."""
    name = f"{arm.task}/{arm.setting}/{arm.approach}"
    n = len(arm.spearman)
    if n == 0:
        raise ValueError(f"{name}: no nets")
    if len(arm.ndcg) != n or (arm.kendall is not None and len(arm.kendall) != n):
        raise ValueError(f"{name}: the metrics are of different numbers of nets")
    if arm.n_agents < 1 or not 0 <= arm.n_passing <= arm.n_agents:
        raise ValueError(f"{name}: {arm.n_passing} of {arm.n_agents} agents passing")
    if arm.criterion not in CRITERIA:
        raise ValueError(f"{name}: unknown criterion {arm.criterion!r}")
    try:
        kendall = None if arm.kendall is None else spread(arm.kendall)
        return Row(
            task=arm.task,
            setting=arm.setting,
            approach=arm.approach,
            n_nets=n,
            spearman=spread(arm.spearman),
            ndcg=spread(arm.ndcg),
            kendall=kendall,
            n_agents=arm.n_agents,
            n_passing=arm.n_passing,
            criterion=arm.criterion,
        )
    except ValueError as err:
        raise ValueError(f"{name}: {err}") from None


def rows(arms: Sequence[ArmInputs]) -> list[Row]:
    """Every arm's row: tasks in the order they first appear, then settings in the report's
    order (:func:`~snake_trex.report.calibration_summary.setting_key`), then approaches.
    ValueError for an arm given twice."""
    tasks = list(dict.fromkeys(a.task for a in arms))
    seen: set[tuple[str, str, str]] = set()
    for a in arms:
        key = (a.task, a.setting, a.approach)
        if key in seen:
            raise ValueError(f"{'/'.join(key)}: given twice")
        seen.add(key)
    ordered = sorted(arms, key=lambda a: (tasks.index(a.task), setting_key(a.setting), a.approach))
    return [arm_row(a) for a in ordered]


@dataclass(frozen=True)
class Correlation:
    """Spearman's ρ across the arms of ``scope`` (a task, or every task) between an arm's
    mean test ``metric`` and the fraction of its agents passing, or why there is none."""

    scope: str
    metric: str
    n: int
    rho: float | None
    missing: str | None


ALL_TASKS = "all tasks"
"""The scope of the correlation over every arm of every task."""


def _correlation(scope: str, metric: str, chosen: Sequence[Row], min_arms: int) -> Correlation:
    from snake_trex.evaluation.metrics import spearman

    n = len(chosen)
    if n < min_arms:
        return Correlation(scope, metric, n, None, f"{n} arms, fewer than {min_arms}")
    spreads = [r.metric(metric) for r in chosen]
    if any(s is None for s in spreads):
        return Correlation(scope, metric, n, None, "not in every arm's ranking file")
    x = [s.mean for s in spreads if s is not None]
    y = [r.fraction for r in chosen]
    if len(set(y)) == 1:
        return Correlation(scope, metric, n, None, "every arm has the same fraction passing")
    if len(set(x)) == 1:
        return Correlation(scope, metric, n, None, "every arm has the same mean")
    return Correlation(scope, metric, n, spearman(x, y), None)


def correlations(table: Sequence[Row], min_arms: int = MIN_ARMS) -> list[Correlation]:
    """Per task (in the rows' order) and, with more than one task, over every arm
    (:data:`ALL_TASKS`; tasks differ in how hard their criterion is, so read it beside the
    per-task ones): Spearman's ρ (average ranks for ties) of each metric's mean against the
    fraction passing, for every metric; none where there are fewer than ``min_arms`` arms,
    a metric some arm lacks, or one side is the same for every arm."""
    tasks = list(dict.fromkeys(r.task for r in table))
    scopes = [(t, [r for r in table if r.task == t]) for t in tasks]
    if len(tasks) > 1:
        scopes.append((ALL_TASKS, list(table)))
    return [
        _correlation(scope, metric, chosen, min_arms)
        for scope, chosen in scopes
        for metric in METRICS
    ]
