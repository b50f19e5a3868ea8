"""Does the ranking approach matter? The numbers of a task's answer (issue 27; beyond the
thesis, its second research question on tasks where the method works).

Pure functions on the report's records (:mod:`~snake_trex.report.calibration_summary`):

* every declared setting (a params file) becomes a :class:`SettingPlan`: its approaches,
  agents and loss, and its **recipe**, the name of the first declared setting whose
  params are the same up to ``reward_net.approaches`` and ``reward_net.loss`` (and the
  report's own ``statistics``): T-REX's recipe with its labels and the thesis' timestep
  labels, pairs and triplets, is one recipe; the thesis' set-up another
  (:func:`plan_settings`);
* one :class:`Arm` per setting and approach: its label rule (the approach's ``ranks_by``:
  timesteps or ground-truth returns), loss, tuple size, and the true returns of the
  agents that have run, both protocols; an arm with an agent not run is incomplete and
  gets no statistics (:func:`arms`);
* :func:`answer` normalises the returns (R - untrained) / (ground-truth control -
  untrained) per protocol and computes, with rliable (:mod:`snake_trex.evaluation.
  intervals`), the IQM of every complete arm with its stratified-bootstrap interval, the
  probability of improvement of every triplet arm over every pair arm of the same recipe
  and label rule (the question's headline) and between every two arms of a recipe, and
  the performance profiles. Arms of different recipes are never compared: that compares
  recipes, not ranking approaches.

What cannot be computed is named, never filled in: an arm not run, a task without a
ground-truth control, a ground-truth control that does not beat the untrained one.
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from snake_trex.evaluation.intervals import (
    Interval,
    iqm_intervals,
    normalised_scores,
    performance_profiles,
    probability_of_improvement,
)
from snake_trex.report.calibration_summary import AgentRow, ControlMetrics, RankingRow

PROTOCOLS = ("mean_action", "sampled")

IQM_CUT = 0.25
"""rliable's IQM trims this share of the runs at each end (``scipy.stats.trim_mean``)."""

RECIPE_FREE_KEYS = (("reward_net", "approaches"), ("reward_net", "loss"), ("statistics",))
"""Keys whose values two settings of one recipe may differ in."""


@dataclass(frozen=True)
class Bootstrap:
    """The statistics' settings (``statistics`` of the report's params)."""

    reps: int
    confidence: float
    seed: int
    profile_points: int


@dataclass(frozen=True)
class SettingPlan:
    """What one setting's params declare: its agents per approach, its loss and recipe."""

    name: str
    recipe: str
    loss: str
    approaches: tuple[str, ...]
    agents: tuple[int, ...]

    def expected(self) -> list[tuple[str, int]]:
        """Every agent the setting declares: (approach, agent) in order."""
        return [(a, i) for a in self.approaches for i in self.agents]


def recipe_key(params: Mapping[str, Any]) -> str:
    """The params (a ``model_dump``) without :data:`RECIPE_FREE_KEYS`, as canonical JSON."""
    data = json.loads(json.dumps(params, sort_keys=True, default=str))
    for path in RECIPE_FREE_KEYS:
        node = data
        for key in path[:-1]:
            node = node.get(key, {})
        node.pop(path[-1], None)
    return json.dumps(data, sort_keys=True)


def plan_settings(declared: Sequence[tuple[str, Mapping[str, Any]]]) -> list[SettingPlan]:
    """One plan per ``(name, params dump)`` in order; settings whose params differ only in
    :data:`RECIPE_FREE_KEYS` share the recipe named after the first of them. ValueError
    for a name given twice."""
    recipes: dict[str, str] = {}
    plans = []
    seen: set[str] = set()
    for name, params in declared:
        if name in seen:
            raise ValueError(f"setting {name!r} is declared twice")
        seen.add(name)
        recipe = recipes.setdefault(recipe_key(params), name)
        plans.append(
            SettingPlan(
                name=name,
                recipe=recipe,
                loss=str(params["reward_net"]["loss"]),
                approaches=tuple(params["reward_net"]["approaches"]),
                agents=tuple(params["policy"]["agents"]),
            )
        )
    return plans


@dataclass(frozen=True)
class Arm:
    """One approach of one setting: its declaration and the true returns of the agents
    that have run (agent order), per protocol."""

    setting: str
    approach: str
    recipe: str
    labels: str
    loss: str
    tuple_size: int
    declared: tuple[int, ...]
    returns: Mapping[str, tuple[float, ...]]
    missing: tuple[int, ...]

    @property
    def name(self) -> str:
        return f"{self.setting}/{self.approach}"

    @property
    def complete(self) -> bool:
        return bool(self.declared) and not self.missing


def arms(plans: Sequence[SettingPlan], rows: Sequence[AgentRow]) -> list[Arm]:
    """One arm per plan and approach, grouped by recipe (in the order of the recipes'
    first settings), else in declaration order; an agent without a row is missing (not
    run). Label rule and tuple size come from the approach registry."""
    from snake_trex.preference.approaches import get_approach

    by_agent = {(r.setting, r.approach, r.agent): r for r in rows}
    recipes = list(dict.fromkeys(p.recipe for p in plans))
    out = []
    for plan in sorted(plans, key=lambda p: recipes.index(p.recipe)):
        for approach in plan.approaches:
            spec = get_approach(approach)
            keys = [(plan.name, approach, i) for i in plan.agents]
            run = [by_agent[k] for k in keys if k in by_agent]
            out.append(
                Arm(
                    setting=plan.name,
                    approach=approach,
                    recipe=plan.recipe,
                    labels=spec.ranks_by,
                    loss=plan.loss,
                    tuple_size=spec.tuple_size,
                    declared=plan.agents,
                    returns={
                        "mean_action": tuple(r.true_return_mean_action for r in run),
                        "sampled": tuple(r.true_return_sampled for r in run),
                    },
                    missing=tuple(k[2] for k in keys if k not in by_agent),
                )
            )
    return out


@dataclass(frozen=True)
class Comparison:
    """``P(X > Y)`` of arm X's normalised scores over arm Y's, or why it is missing."""

    x: str
    y: str
    recipe: str
    labels: str | None
    """The label rule both arms share (the headline's), None between any two arms."""
    n_x: int
    n_y: int
    interval: Interval | None
    missing: str | None

    @property
    def reading(self) -> str:
        """``x`` (X better), ``y`` (Y better), ``undecided`` (the interval holds 0.5) or
        ``missing``."""
        if self.interval is None:
            return "missing"
        if self.interval.low > 0.5:
            return "x"
        if self.interval.high < 0.5:
            return "y"
        return "undecided"

    def to_dict(self) -> dict[str, Any]:
        return {
            "x": self.x,
            "y": self.y,
            "recipe": self.recipe,
            "labels": self.labels,
            "n_x": self.n_x,
            "n_y": self.n_y,
            "probability_of_improvement": None
            if self.interval is None
            else self.interval.to_dict(),
            "reading": self.reading,
            "missing": self.missing,
        }


@dataclass(frozen=True)
class Answer:
    """A task's answer: per arm its IQM per protocol and agents above the best training
    demonstration, the comparisons, the performance profiles (``protocol``)."""

    protocol: str
    bootstrap: Bootstrap
    best_demo: float
    scales: Mapping[str, tuple[float, float] | str]
    """protocol -> (untrained, ground truth) true return, or why there is no scale."""
    arms: tuple[Arm, ...]
    iqm: Mapping[str, Mapping[str, Interval]]
    """arm -> protocol -> IQM of the normalised scores (complete arms, scaled protocols)."""
    above_best: Mapping[str, Mapping[str, int]]
    ranking: Mapping[str, RankingRow]
    headline: tuple[Comparison, ...]
    pairwise: tuple[Comparison, ...]
    profiles: Mapping[str, Any]
    """arm -> :class:`~snake_trex.evaluation.intervals.Profile` on ``protocol``."""

    def to_dict(self) -> dict[str, Any]:
        scales = {
            p: {"untrained": s[0], "ground_truth": s[1]} if isinstance(s, tuple) else {"missing": s}
            for p, s in self.scales.items()
        }
        arms_out = []
        for arm in self.arms:
            ranking = self.ranking.get(arm.name)
            arms_out.append(
                {
                    "setting": arm.setting,
                    "approach": arm.approach,
                    "recipe": arm.recipe,
                    "labels": arm.labels,
                    "loss": arm.loss,
                    "tuple_size": arm.tuple_size,
                    "agents": list(arm.declared),
                    "not_run": list(arm.missing),
                    "iqm": {p: i.to_dict() for p, i in self.iqm.get(arm.name, {}).items()},
                    "above_best_demonstration": dict(self.above_best.get(arm.name, {})),
                    "ranking": None if ranking is None else ranking.to_dict(),
                }
            )
        return {
            "protocol": self.protocol,
            "bootstrap_reps": self.bootstrap.reps,
            "confidence": self.bootstrap.confidence,
            "seed": self.bootstrap.seed,
            "best_training_demonstration": self.best_demo,
            "scales": scales,
            "arms": arms_out,
            "triplet_over_pair": [c.to_dict() for c in self.headline],
            "pairwise": [c.to_dict() for c in self.pairwise],
        }


def trimmed(n: int) -> int:
    """Agents the IQM of ``n`` agents drops at each end (5: 1, the mean of the middle 3;
    3: none, the plain mean)."""
    return int(IQM_CUT * n)


def _scales(controls: Mapping[str, ControlMetrics]) -> dict[str, tuple[float, float] | str]:
    out: dict[str, tuple[float, float] | str] = {}
    for protocol in PROTOCOLS:
        if "untrained" not in controls or "ground_truth" not in controls:
            missing = [k for k in ("untrained", "ground_truth") if k not in controls]
            out[protocol] = f"the {' and '.join(missing)} control is not run"
            continue
        untrained = getattr(controls["untrained"], protocol)["ground_truth_return_mean"]
        truth = getattr(controls["ground_truth"], protocol)["ground_truth_return_mean"]
        if not truth > untrained:
            out[protocol] = (
                f"the ground-truth control's true return ({truth:.2f}) does not exceed the "
                f"untrained control's ({untrained:.2f})"
            )
        else:
            out[protocol] = (float(untrained), float(truth))
    return out


def _pairs(all_arms: Sequence[Arm]) -> tuple[list[tuple[Arm, Arm, str]], list[tuple[Arm, Arm]]]:
    """(triplet arm, pair arm, label rule) of one recipe and rule; every two arms of a recipe."""
    headline, pairwise = [], []
    for i, a in enumerate(all_arms):
        for b in all_arms[i + 1 :]:
            if a.recipe == b.recipe:
                pairwise.append((a, b))
    for x in all_arms:
        for y in all_arms:
            if (
                x.recipe == y.recipe
                and x.labels == y.labels
                and x.tuple_size == 3
                and y.tuple_size == 2
            ):
                headline.append((x, y, x.labels))
    return headline, pairwise


def answer(
    all_arms: Sequence[Arm],
    controls: Mapping[str, ControlMetrics],
    best_demo: float,
    ranking: Sequence[RankingRow],
    bootstrap: Bootstrap,
    protocol: str,
) -> Answer:
    """The task's answer (module docstring); ``protocol`` is the comparisons' and the
    profiles' (the table protocol)."""
    if protocol not in PROTOCOLS:
        raise ValueError(f"protocol: expected one of {PROTOCOLS}, got {protocol!r}")
    scales = _scales(controls)
    scores: dict[str, dict[str, np.ndarray]] = {p: {} for p in PROTOCOLS}
    for p in PROTOCOLS:
        scale = scales[p]
        if isinstance(scale, tuple):
            for arm in all_arms:
                if arm.complete:
                    scores[p][arm.name] = normalised_scores(arm.returns[p], *scale)
    iqm: dict[str, dict[str, Interval]] = {}
    for p in PROTOCOLS:
        if scores[p]:
            for name, interval in iqm_intervals(
                scores[p], bootstrap.reps, bootstrap.confidence, bootstrap.seed
            ).items():
                iqm.setdefault(name, {})[p] = interval
    above = {
        arm.name: {p: sum(r > best_demo for r in arm.returns[p]) for p in PROTOCOLS}
        for arm in all_arms
    }
    done: dict[tuple[str, str], Interval] = {}

    def compare(x: Arm, y: Arm, labels: str | None) -> Comparison:
        missing = None
        interval = None
        scale = scales[protocol]
        if not isinstance(scale, tuple):
            missing = f"no normalisation: {scale}"
        elif not (x.complete and y.complete):
            missing = "not run: " + ", ".join(a.name for a in (x, y) if not a.complete)
        else:
            key = (x.name, y.name)
            if key not in done:
                done[key] = probability_of_improvement(
                    scores[protocol][x.name],
                    scores[protocol][y.name],
                    bootstrap.reps,
                    bootstrap.confidence,
                    bootstrap.seed,
                )
            interval = done[key]
        return Comparison(
            x.name, y.name, x.recipe, labels, len(x.declared), len(y.declared), interval, missing
        )

    heads, pairs = _pairs(all_arms)
    headline = tuple(compare(x, y, labels) for x, y, labels in heads)
    pairwise = tuple(compare(x, y, None) for x, y in pairs)
    profiles: dict[str, Any] = {}
    if scores[protocol]:
        values = np.concatenate(list(scores[protocol].values()))
        low, high = min(0.0, float(values.min())), max(1.0, float(values.max()))
        taus = np.linspace(low, high, bootstrap.profile_points)
        profiles = performance_profiles(
            scores[protocol], taus, bootstrap.reps, bootstrap.confidence, bootstrap.seed
        )
    by_arm = {f"{r.setting}/{r.approach}": r for r in ranking}
    return Answer(
        protocol=protocol,
        bootstrap=bootstrap,
        best_demo=best_demo,
        scales=scales,
        arms=tuple(all_arms),
        iqm=iqm,
        above_best=above,
        ranking={a.name: by_arm[a.name] for a in all_arms if a.name in by_arm},
        headline=headline,
        pairwise=pairwise,
        profiles=profiles,
    )
