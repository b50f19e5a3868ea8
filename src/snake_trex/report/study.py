"""The paper-scale study of the learned-reward RL (issue 20, ``studies/paper_scale/``).

Each variant is one DVC experiment of the study pipeline. Its ``summary`` stage applies
the criterion declared in ``studies/paper_scale/study.yaml`` before any run
(:func:`experiment_summary`); the study table gathers every experiment's summary from
``dvc exp show --json`` (:func:`experiment_records`, :func:`study_rows`).

The criterion is a named choice of the study (``criterion`` in its ``study.yaml``,
:data:`CRITERIA`):

* ``walks`` (the snake, studies 2 and 3): an agent *walks* when, with its mean action
  (mean over ``policy.evaluation_seeds``), it moves at least ``policy.min_distance`` and
  its ground-truth return exceeds the untrained control's mean by more than ``K_STD`` of
  that control's std (its evaluation episodes over the same PPO seeds, pooled);
* ``swims`` (study 4 on Swimmer-v5, docs/calibration.md): an agent *swims* when its
  ground-truth return with the mean action is above the best training demonstration's
  true return (:func:`swim_summary`); the table gives the IQM of the normalised score
  beside the count (:func:`normalised_iqm`).

Either way the yardstick passes when a majority of the ground-truth agents meet it. A
study that declares ``statistics`` gets the IQM beside its count under either criterion
(:func:`with_statistics`; study 5 under ``walks``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from snake_trex.evaluation.controls import K_STD, Stat

PROTOCOL = "mean_action"
"""The protocol the criterion reads; the sampled one is reported beside it."""


def tail_mean(values: np.ndarray) -> float:
    """Mean of the last tenth (at least one) of a learning curve's finite values."""
    values = np.asarray(values, dtype=float)
    values = values[np.isfinite(values)]
    if values.size == 0:
        return math.nan
    return float(values[-max(1, values.size // 10) :].mean())


def agent_row(metrics: Mapping[str, Any], curve: Mapping[str, np.ndarray] | None) -> dict:
    """One agent's evaluation (``evaluate-policy``'s JSON) and the end of its curve."""
    mean = metrics["protocols"]["mean_action"]["summary"]
    sampled = metrics["protocols"]["sampled"]["summary"]
    learned = np.asarray(curve["learned_return"], float) if curve else np.array([math.nan])
    return {
        "distance_mean_action": mean["distance_mean"],
        "true_return_mean_action": mean["ground_truth_return_mean"],
        "power_reward_mean_action": mean.get("power_reward_mean", math.nan),  # the snake's
        "distance_sampled": sampled["distance_mean"],
        "true_return_sampled": sampled["ground_truth_return_mean"],
        "learned_return_end": tail_mean(learned),
        "true_return_end": tail_mean(curve["ground_truth_return"]) if curve else math.nan,
    }


def pooled_stat(evaluations: Iterable[Mapping[str, Any]], protocol: str = PROTOCOL) -> Stat:
    """Mean and population std of the true return over every episode of ``evaluations``."""
    returns = [
        e["ground_truth_return"] for m in evaluations for e in m["protocols"][protocol]["episodes"]
    ]
    if not returns:
        raise ValueError("no evaluation episodes")
    return Stat(float(np.mean(returns)), float(np.std(returns)))


def walks(row: Mapping[str, float], untrained: Stat, min_distance: float, k: float = K_STD) -> bool:
    """The declared per-agent criterion (module docstring)."""
    return bool(
        row["distance_mean_action"] >= min_distance
        and row["true_return_mean_action"] > untrained.mean + k * untrained.std
    )


def _mean(rows: Sequence[Mapping[str, float]], key: str) -> float:
    return float(np.mean([r[key] for r in rows])) if rows else math.nan


def experiment_summary(
    agents: Mapping[str, Mapping[str, float]],
    ground_truth: Mapping[str, Mapping[str, float]],
    untrained: Stat,
    min_distance: float,
    k: float = K_STD,
) -> dict:
    """The criterion over one experiment's agents, with its yardstick beside them.

    ``agents`` / ``ground_truth``: :func:`agent_row` by name; the yardstick passes when a
    majority of the ground-truth agents walk.
    """
    if not agents or not ground_truth:
        raise ValueError("an experiment needs agents and ground-truth controls")
    learned = list(agents.values())
    truth = list(ground_truth.values())
    gt_walking = sum(walks(r, untrained, min_distance, k) for r in truth)
    return {
        "walking": sum(walks(r, untrained, min_distance, k) for r in learned),
        "n_agents": len(learned),
        "mean_true_return": _mean(learned, "true_return_mean_action"),
        "mean_distance": _mean(learned, "distance_mean_action"),
        "mean_distance_sampled": _mean(learned, "distance_sampled"),
        "mean_true_return_sampled": _mean(learned, "true_return_sampled"),
        "mean_power_reward": _mean(learned, "power_reward_mean_action"),
        "mean_learned_return_end": _mean(learned, "learned_return_end"),
        "gt_walking": gt_walking,
        "gt_n_agents": len(truth),
        "gt_mean_true_return": _mean(truth, "true_return_mean_action"),
        "gt_mean_distance": _mean(truth, "distance_mean_action"),
        "yardstick_passes": 2 * gt_walking > len(truth),
        "untrained_true_return_mean": untrained.mean,
        "untrained_true_return_std": untrained.std,
        "true_return_threshold": untrained.mean + k * untrained.std,
        "min_distance": min_distance,
        "agents": {name: dict(row) for name, row in agents.items()},
        "ground_truth": {name: dict(row) for name, row in ground_truth.items()},
    }


def swims(row: Mapping[str, float], best_demo: float) -> bool:
    """Study 4's per-agent criterion: mean-action true return above ``best_demo``."""
    return bool(row["true_return_mean_action"] > best_demo)


def swim_summary(
    agents: Mapping[str, Mapping[str, float]],
    ground_truth: Mapping[str, Mapping[str, float]],
    untrained: Stat,
    best_demo: float,
) -> dict:
    """Study 4's criterion over one experiment's agents (``swims``; docs/calibration.md,
    "Study 4 on Swimmer"), with the ground-truth yardstick and both controls beside them.

    ``agents`` / ``ground_truth``: :func:`agent_row` by name; ``best_demo`` is the best
    training demonstration's true return; the yardstick passes when a majority of the
    ground-truth agents swim.
    """
    if not agents or not ground_truth:
        raise ValueError("an experiment needs agents and ground-truth controls")
    if not math.isfinite(best_demo):
        raise ValueError(f"best training demonstration's return must be finite, got {best_demo}")
    learned = list(agents.values())
    truth = list(ground_truth.values())
    gt_swimming = sum(swims(r, best_demo) for r in truth)
    return {
        "criterion": "swims",
        "swimming": sum(swims(r, best_demo) for r in learned),
        "n_agents": len(learned),
        "mean_true_return": _mean(learned, "true_return_mean_action"),
        "mean_distance": _mean(learned, "distance_mean_action"),
        "mean_true_return_sampled": _mean(learned, "true_return_sampled"),
        "mean_distance_sampled": _mean(learned, "distance_sampled"),
        "mean_learned_return_end": _mean(learned, "learned_return_end"),
        "gt_swimming": gt_swimming,
        "gt_n_agents": len(truth),
        "gt_mean_true_return": _mean(truth, "true_return_mean_action"),
        "gt_mean_distance": _mean(truth, "distance_mean_action"),
        "yardstick_passes": 2 * gt_swimming > len(truth),
        "untrained_true_return_mean": untrained.mean,
        "untrained_true_return_std": untrained.std,
        "best_demo_true_return": best_demo,
        "true_return_threshold": best_demo,
        "agents": {name: dict(row) for name, row in agents.items()},
        "ground_truth": {name: dict(row) for name, row in ground_truth.items()},
    }


def normalised_iqm(summary: Mapping[str, Any], reps: int, confidence: float, seed: int) -> dict:
    """The IQM of one experiment's normalised scores (R - untrained) / (ground truth -
    untrained), mean action, with its stratified-bootstrap interval
    (:mod:`snake_trex.evaluation.intervals`); R is each agent's mean-action true return,
    untrained the untrained control's pooled mean, ground truth the ground-truth agents'
    mean. Empty (no IQM) where the ground-truth control does not beat the untrained one."""
    from snake_trex.evaluation.intervals import iqm_intervals, normalised_scores

    returns = [row["true_return_mean_action"] for row in (summary.get("agents") or {}).values()]
    untrained = float(summary["untrained_true_return_mean"])
    truth = float(summary["gt_mean_true_return"])
    if not returns or not truth > untrained:
        return {}
    scores = normalised_scores(returns, untrained, truth)
    (interval,) = iqm_intervals({"agents": scores}, reps, confidence, seed).values()
    return {"iqm": interval.point, "iqm_low": interval.low, "iqm_high": interval.high}


def noise_return_summary(noise: Sequence[float], returns: Sequence[float]) -> dict[str, float]:
    """D-REX's noise roll-outs on a Gymnasium task: their mean and best true return and
    Spearman's rank correlation of the ranking (less noise ranked higher) with it."""
    from scipy.stats import spearmanr

    rank = -np.asarray(noise, float)
    r = np.asarray(returns, float)
    if rank.size < 2 or r.shape != rank.shape:
        raise ValueError("need at least two noise roll-outs, each with its return")
    return {
        "noise_demo_mean_return": float(r.mean()),
        "noise_demo_best_return": float(r.max()),
        "spearman_noise_return": float(spearmanr(rank, r).statistic),
    }


@dataclass(frozen=True)
class Criterion:
    """A study's declared criterion (``criterion`` in its study.yaml): the summary key of
    its count (and ``gt_`` + it, the yardstick's), the columns of study.md and of
    study.csv (after ``rank``), whether the table reads the snake's demonstration measures
    or the IQM of normalised scores, and the note under study.md (of the agents per
    variant), if any."""

    name: str
    verb: str
    count: str
    markdown_columns: tuple[str, ...]
    csv_columns: tuple[str, ...]
    snake_demonstrations: bool
    normalised_iqm: bool
    note: Callable[[int], str] | None = None


SWIM_MARKDOWN_COLUMNS = (
    "rank", "variant", "status", "swimming", "n_agents", "mean_true_return", "mean_distance",
    "mean_true_return_sampled", "mean_distance_sampled", "iqm", "iqm_low", "iqm_high",
    "best_demo_true_return", "untrained_true_return_mean", "noise_demo_mean_return",
    "spearman_noise_return", "gt_swimming", "gt_mean_true_return", "gt_mean_distance",
    "yardstick_passes", "carried_from",
)  # fmt: skip


def criterion(name: object) -> Criterion:
    """The criterion of :data:`CRITERIA` named ``name``; ValueError naming the choices."""
    if not isinstance(name, str) or name not in CRITERIA:
        raise ValueError(f"criterion: expected one of {', '.join(CRITERIA)}, got {name!r}")
    return CRITERIA[name]


IQM_COLUMNS = ("iqm", "iqm_low", "iqm_high")
"""The normalised score's IQM and its interval (:func:`normalised_iqm`) in a table."""


def _iqm_note(n_agents: int, verb: str) -> str:
    """What a table with the IQM beside its count says of both (:func:`walk_note`,
    :func:`swim_note`), ``verb`` the criterion's."""
    return (
        f"{n_agents} agents per variant are too few to order variants whose counts differ by "
        "one; iqm is the interquartile mean of (R - untrained) / (ground truth - untrained) "
        "with its 95 % stratified-bootstrap interval [iqm_low, iqm_high]. The study decides "
        f"only where the yardstick passes (a majority of the ground-truth agents {verb})."
    )


def walk_note(n_agents: int) -> str:
    """The sentence under a ``walks`` table that declares ``statistics`` (study 5, docs/rl.md)."""
    return (
        "An agent walks when its mean-action distance is at least min_distance and its "
        "mean-action true return is above true_return_threshold (the untrained control's "
        f"mean plus {K_STD:g} standard deviations). " + _iqm_note(n_agents, "walk")
    )


def with_statistics(chosen: Criterion) -> Criterion:
    """``chosen`` for a study that declares ``statistics``: the IQM columns after the mean
    learned return (a ``walks`` table has none of its own; study 5 declares them), and a
    note saying what the IQM is and that a few agents cannot order close counts."""
    if chosen.normalised_iqm:
        return chosen

    def spliced(columns: tuple[str, ...]) -> tuple[str, ...]:
        i = (
            columns.index("mean_learned_return_end") + 1
            if "mean_learned_return_end" in columns
            else len(columns)
        )
        return (*columns[:i], *IQM_COLUMNS, *columns[i:])

    return replace(
        chosen,
        markdown_columns=spliced(chosen.markdown_columns),
        csv_columns=spliced(chosen.csv_columns),
        normalised_iqm=True,
        note=chosen.note or walk_note,
    )


def swim_note(n_agents: int) -> str:
    """The sentence under study 4's table (docs/calibration.md, its yardstick)."""
    return (
        "An agent swims when its mean-action true return is above the best training "
        "demonstration's (best_demo_true_return). " + _iqm_note(n_agents, "swim")
    )


def _data(entry: Mapping[str, Any]) -> Mapping[str, Any]:
    return entry.get("data") or {}


def _file_data(files: Mapping[str, Any] | None, suffix: str) -> Mapping[str, Any] | None:
    for path, content in (files or {}).items():
        if path.replace("\\", "/").endswith(suffix):
            return (content or {}).get("data")
    return None


def _evaluations(metrics: Mapping[str, Any] | None, metrics_dir: str) -> dict[str, dict]:
    """``{"policy/pair_0": {"mean_action": summary, "sampled": summary}, ...}``: the
    protocol summaries of every agent and control evaluation under ``metrics_dir``."""
    out = {}
    for path, content in (metrics or {}).items():
        path = path.replace("\\", "/")
        at = path.find(metrics_dir)
        if at < 0 or not path.endswith(".json"):
            continue
        name = path[at + len(metrics_dir) :].removesuffix(".json")
        data = (content or {}).get("data") or {}
        if name.split("/")[0] in ("policy", "control") and "protocols" in data:
            out[name] = {k: v["summary"] for k, v in data["protocols"].items()}
    return out


def demonstration_summary(
    timestep: Sequence[float], distance: Sequence[float], power: Sequence[float], n_train: int
) -> dict[str, float]:
    """The training demonstrations (the first ``n_train`` by checkpoint, section 4.1):
    their mean and best distance, and what a ranking by checkpoint carries: Spearman's
    rank correlation of the checkpoint index with distance and with power return."""
    from scipy.stats import spearmanr

    order = np.argsort(np.asarray(timestep, float), kind="stable")[:n_train]
    t = np.asarray(timestep, float)[order]
    d = np.asarray(distance, float)[order]
    pr = np.asarray(power, float)[order]
    if t.size < 2:
        raise ValueError("need at least two training demonstrations")
    return {
        "demo_mean_distance": float(d.mean()),
        "demo_best_distance": float(d.max()),
        "demo_mean_power_reward": float(pr.mean()),
        "spearman_checkpoint_distance": float(spearmanr(t, d).statistic),
        "spearman_checkpoint_power": float(spearmanr(t, pr).statistic),
    }


def noise_demonstration_summary(
    noise: Sequence[float], distance: Sequence[float], power: Sequence[float]
) -> dict[str, float]:
    """D-REX's noise roll-outs (issue 20 (e)): their mean and best distance, and what a
    ranking by noise level carries: Spearman's rank correlation of the ranking (less
    noise ranked higher, i.e. of -ε) with distance and with power return."""
    from scipy.stats import spearmanr

    rank = -np.asarray(noise, float)
    d = np.asarray(distance, float)
    pr = np.asarray(power, float)
    if rank.size < 2 or d.shape != rank.shape or pr.shape != rank.shape:
        raise ValueError("need at least two noise roll-outs, each with distance and power")
    return {
        "noise_demo_mean_distance": float(d.mean()),
        "noise_demo_best_distance": float(d.max()),
        "spearman_noise_distance": float(spearmanr(rank, d).statistic),
        "spearman_noise_power": float(spearmanr(rank, pr).statistic),
    }


def record_demonstrations(record: Mapping[str, Any], metrics: Mapping[str, Any]) -> dict:
    """:func:`demonstration_summary` of an experiment's ``metrics/demonstrations.json``
    (its per-checkpoint lists, which ``dvc exp show`` leaves out), with its n_train."""
    return demonstration_summary(
        metrics["timestep"], metrics["distance"], metrics["power_reward"],
        record["params"]["data"]["n_train"],
    )  # fmt: skip


def experiment_records(
    exp_show: Sequence[Mapping[str, Any]], params_suffix: str, summary_suffix: str
) -> dict[str, dict]:
    """Every named experiment of ``dvc exp show --json``: its params, summary metrics,
    its agents' and controls' protocol summaries (``evaluations``), its own commit
    (``rev``) and the commit it ran from (``baseline``: the code it ran).

    Experiments that have not succeeded (DVC's executor state: queued, running, failed)
    are kept with their state and ``summary`` None, so the table names them instead of
    dropping them; a running experiment's partial metrics are not read.
    """
    metrics_dir = summary_suffix.rsplit("/", 1)[0] + "/"
    out: dict[str, dict] = {}
    for base in exp_show:
        baseline = base.get("rev")  # the commit the experiments ran from (their code)
        for exp in base.get("experiments") or []:
            for rev in exp.get("revs") or []:
                name = rev.get("name")
                data = _data(rev)
                if not name:
                    continue
                metrics = data.get("metrics")
                state = (exp.get("executor") or {}).get("state") or ""
                if state and state != "success":  # queued, running, failed: no result yet
                    out[name] = {"params": None, "summary": None, "evaluations": {},
                                 "rev": None, "status": state, "baseline": baseline}  # fmt: skip
                    continue
                out[name] = {
                    "params": _file_data(data.get("params"), params_suffix),
                    "summary": _file_data(metrics, summary_suffix),
                    "rev": rev.get("rev"),
                    "baseline": baseline,
                    "evaluations": _evaluations(metrics, metrics_dir),
                    "status": state or "success",
                }
    return out


def carry_records(
    current: Mapping[str, Mapping[str, Any]],
    previous: Mapping[str, Mapping[str, Any]],
    variants: Iterable[str],
) -> dict[str, dict]:
    """``current`` with every declared variant that has no result there taken from
    ``previous`` (an earlier study table's ``experiments.json``) where that has one, marked
    ``carried``. DVC's experiment refs live in the clone that ran them, so a study that
    spans sessions on machines that are not kept keeps its finished variants this way; a
    result of ``current`` always wins."""
    out = {name: dict(rec) for name, rec in current.items()}
    for name in variants:
        if (out.get(name) or {}).get("summary") is not None:
            continue
        old = previous.get(name)
        if isinstance(old, Mapping) and old.get("summary") is not None:
            out[name] = {**old, "carried": True}
    return out


PROTOCOL_COLUMNS = (
    "variant",
    "initial_std",
    "kind",
    "protocol",
    "n",
    "distance_mean",
    "distance_std",
    "power_reward_mean",
    "power_reward_std",
    "true_return_mean",
)

KINDS = {"policy/": "learned_reward", "control/ground_truth_": "ground_truth",
         "control/untrained_": "untrained"}  # fmt: skip


def protocol_rows(records: Mapping[str, Mapping[str, Any]], variants: Iterable[str]) -> list[dict]:
    """Per finished variant, kind of agent and protocol: the mean over agents of each
    agent's mean distance, power return and true return, and the std over agents (issue
    20, item 5: which protocol and initial std the printed rows are consistent with)."""
    rows = []
    for variant in variants:
        rec = records.get(variant) or {}
        evaluations = rec.get("evaluations") or {}
        params = rec.get("params") or {}
        if not rec.get("summary") or not evaluations or "policy" not in params:
            continue  # not finished: a running experiment shows part of its metrics
        initial_std = math.exp(params["policy"]["log_std_init"])
        for prefix, kind in KINDS.items():
            chosen = [v for name, v in sorted(evaluations.items()) if name.startswith(prefix)]
            for protocol in ("mean_action", "sampled"):
                summaries = [c[protocol] for c in chosen if protocol in c]
                if not summaries:
                    continue
                d = [s["distance_mean"] for s in summaries]
                pr = [s.get("power_reward_mean", math.nan) for s in summaries]
                rows.append({
                    "variant": variant, "initial_std": initial_std, "kind": kind,
                    "protocol": protocol, "n": len(summaries),
                    "distance_mean": float(np.mean(d)), "distance_std": float(np.std(d)),
                    "power_reward_mean": float(np.mean(pr)),
                    "power_reward_std": float(np.std(pr)),
                    "true_return_mean": float(np.mean(
                        [s["ground_truth_return_mean"] for s in summaries])),
                })  # fmt: skip
    return rows


STUDY_COLUMNS = (
    "variant",
    "within_thesis",
    "status",
    "walking",
    "n_agents",
    "mean_distance",
    "mean_true_return",
    "mean_distance_sampled",
    "mean_true_return_sampled",
    "mean_power_reward",
    "mean_learned_return_end",
    "demo_mean_distance",
    "demo_best_distance",
    "spearman_checkpoint_distance",
    "spearman_checkpoint_power",
    "noise_demo_mean_distance",
    "noise_demo_best_distance",
    "spearman_noise_distance",
    "spearman_noise_power",
    "gt_walking",
    "gt_mean_distance",
    "gt_mean_true_return",
    "true_return_threshold",
    "yardstick_passes",
    "carried_from",
)


MARKDOWN_COLUMNS = (
    "rank", "variant", "within_thesis", "status", "walking", "n_agents", "mean_distance",
    "mean_true_return", "mean_distance_sampled", "mean_learned_return_end",
    "demo_mean_distance", "spearman_checkpoint_distance", "noise_demo_mean_distance",
    "spearman_noise_distance", "gt_walking", "gt_mean_distance",
    "gt_mean_true_return", "true_return_threshold", "yardstick_passes", "carried_from",
)  # fmt: skip
"""The study table's columns in study.md (study.csv has every column)."""

SWIM_COLUMNS = (
    "variant", "status", "swimming", "n_agents", "mean_true_return", "mean_distance",
    "mean_true_return_sampled", "mean_distance_sampled", "mean_learned_return_end", "iqm",
    "iqm_low", "iqm_high", "best_demo_true_return", "untrained_true_return_mean",
    "untrained_true_return_std", "noise_demo_mean_return", "noise_demo_best_return",
    "spearman_noise_return", "gt_swimming", "gt_n_agents", "gt_mean_true_return",
    "gt_mean_distance", "yardstick_passes", "carried_from",
)  # fmt: skip
"""study.csv's columns under the ``swims`` criterion."""

CRITERIA = {
    "walks": Criterion("walks", "walk", "walking", MARKDOWN_COLUMNS, STUDY_COLUMNS, True, False),
    "swims": Criterion(
        "swims", "swim", "swimming", SWIM_MARKDOWN_COLUMNS, SWIM_COLUMNS, False, True, swim_note
    ),
}
"""The named criteria a study's study.yaml can declare (module docstring)."""


def study_rows(
    variants: Mapping[str, Mapping[str, Any]],
    records: Mapping[str, Mapping[str, Any]],
    count: str = "walking",
) -> list[dict]:
    """One row per declared variant, in the declared order, run or not.

    Ranked by the criterion where the yardstick passes: the agents that meet it (summary
    key ``count``: walking, swimming), then mean true return (mean action); a variant
    without a summary gets its status (``not run`` when DVC has no experiment).
    """
    rows = []
    for name, spec in variants.items():
        rec = records.get(name)
        summary = rec["summary"] if rec else None
        row: dict[str, Any] = {
            "variant": name,
            "within_thesis": bool(spec.get("within_thesis", False)),
        }
        if summary is None:
            row["status"] = (rec["status"] or "no result") if rec else "not run"
        else:
            row["status"] = "done"
            row.update({c: summary.get(c) for c in (*STUDY_COLUMNS, *SWIM_COLUMNS) if c in summary})
            row.update(rec.get("demonstrations") or {})
            if rec.get("carried"):  # from an earlier session's table: its experiment's commit
                row["carried_from"] = (rec.get("rev") or "")[:7]
        rows.append(row)
    # a result counts only where its yardstick passes (study.yaml): the others get no rank
    done = [r for r in rows if r["status"] == "done" and r.get("yardstick_passes")]
    done.sort(key=lambda r: (-r[count], -r["mean_true_return"]))
    for rank, r in enumerate(done, 1):
        r["rank"] = rank
    return rows


def agent_rows(records: Mapping[str, Mapping[str, Any]], variants: Iterable[str]) -> list[dict]:
    """Every agent and ground-truth control of every finished declared variant."""
    out = []
    for name in variants:
        summary = (records.get(name) or {}).get("summary")
        if not summary:
            continue
        for kind in ("agents", "ground_truth"):
            for agent, row in (summary.get(kind) or {}).items():
                out.append({"variant": name, "kind": kind, "agent": agent, **row})
    return out


RELABEL_COLUMNS = (
    "variant",
    "agent",
    "round",
    "timestep",
    "labels_total",
    "agent_distance_mean",
    "agent_return_mean",
    "agent_preferred_share",
    "teacher_agreement_before",
    "learned_advantage_before",
    "fine_tune_val_accuracy",
)
"""relabel.csv: one row per relabelling round of every agent (issue 20 (h))."""


def relabel_rows(variant: str, agent: str, agent_metrics: Mapping[str, Any]) -> list[dict]:
    """The rounds an agent's evaluation metrics carry (``relabel.rounds``, from its
    ``agent.json``), one row each; the per-net lists as their mean over the nets."""
    rounds = (agent_metrics.get("relabel") or {}).get("rounds") or []
    rows = []
    for record in rounds:
        row = {"variant": variant, "agent": agent}
        for key in RELABEL_COLUMNS[2:]:
            value = record.get(key)
            row[key] = float(np.mean(value)) if isinstance(value, list) else value
        rows.append(row)
    return rows


def _fmt(value: object) -> str:
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return "" if math.isnan(value) else f"{value:.2f}"
    return "" if value is None else str(value)


def provenance_note(commits: Mapping[str, str | None]) -> str:
    """The sentence above the study table: which commit's code each finished variant ran
    (``commits``: variant -> the commit its experiment ran from, None where its record
    does not say), so that a reader does not take the results for the current code's."""
    if not commits:
        return "No declared variant has a result yet."
    groups: dict[str | None, list[str]] = {}
    for variant, commit in commits.items():
        groups.setdefault(commit, []).append(variant)
    sentences = [
        f"Ran at commit {commit[:7]} (the code of that commit, not of the current main): "
        + ", ".join(variants)
        + "."
        for commit, variants in groups.items()
        if commit is not None
    ]
    if None in groups:
        sentences.append(
            "The commit is not recorded for "
            + ", ".join(groups[None])
            + " (an earlier study table's record, made before study-table kept it)."
        )
    return " ".join(sentences)


def markdown_table(rows: Sequence[Mapping[str, Any]], columns: Sequence[str]) -> str:
    """A GitHub table of ``rows`` (missing cells empty)."""
    lines = ["| " + " | ".join(columns) + " |", "|" + " --- |" * len(columns)]
    lines += ["| " + " | ".join(_fmt(r.get(c)) for c in columns) + " |" for r in rows]
    return "\n".join(lines) + "\n"
