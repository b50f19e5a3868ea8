"""Collect the mitigation study into ``repro/study/``: every variant, the losers included.

* ``agents.csv``: one row per variant, approach and agent: the mean-action and sampled
  evaluations (mean over the evaluation seeds), x / y displacement, final yaw, and from
  the learning curve the learned and ground-truth return of the last tenth of training
  episodes and the largest learned return;
* ``summary.csv``: one row per variant and approach set, with the declared criterion
  (agents >= 1 m with their mean action; mean ground-truth return) and the rank;
* ``controls.csv``: the control agents at the study's and the paper's scale;
* ``stage_a_ranking.json``: stage A's variants ordered by the criterion;
* ``curves/``: every learning curve; ``figure_curves.png``: learned vs true return.
"""

from __future__ import annotations

import csv
import json
import math
import shutil
import statistics
from pathlib import Path

import numpy as np

from snake_trex.rl.curves import read_curve

AGENT_COLUMNS = (
    "variant",
    "approach",
    "agent",
    "distance_mean_action",
    "distance_mean_action_std",
    "dx_mean_action",
    "dy_mean_action",
    "final_yaw_mean_action",
    "true_return_mean_action",
    "power_reward_mean_action",
    "distance_sampled",
    "true_return_sampled",
    "learned_return_end",
    "learned_return_max",
    "true_return_end",
    "distance_end",
    "timesteps",
)


def _tail_mean(values: np.ndarray) -> float:
    values = values[~np.isnan(values)]
    if values.size == 0:
        return math.nan
    return float(values[-max(1, values.size // 10) :].mean())


def agent_row(variant: str, approach: str, agent: int, metrics: dict, curve: dict) -> dict:
    mean = metrics["protocols"]["mean_action"]["summary"]
    sampled = metrics["protocols"]["sampled"]["summary"]
    learned = curve["learned_return"] if curve else np.array([math.nan])
    return {
        "variant": variant,
        "approach": approach,
        "agent": agent,
        "distance_mean_action": mean["distance_mean"],
        "distance_mean_action_std": mean["distance_std"],
        "dx_mean_action": mean["dx_mean"],
        "dy_mean_action": mean["dy_mean"],
        "final_yaw_mean_action": mean["final_yaw_mean"],
        "true_return_mean_action": mean["ground_truth_return_mean"],
        "power_reward_mean_action": mean["power_reward_mean"],
        "distance_sampled": sampled["distance_mean"],
        "true_return_sampled": sampled["ground_truth_return_mean"],
        "learned_return_end": _tail_mean(learned),
        "learned_return_max": float(np.nanmax(learned)) if np.isfinite(learned).any() else math.nan,
        "true_return_end": _tail_mean(curve["ground_truth_return"]) if curve else math.nan,
        "distance_end": _tail_mean(curve["distance"]) if curve else math.nan,
        "timesteps": int(curve["timestep"][-1]) if curve and curve["timestep"].size else 0,
    }


def criterion(rows: list[dict], min_distance: float = 1.0) -> tuple[int, float]:
    """(agents >= 1 m with their mean action, mean true return of the mean action)."""
    moved = sum(r["distance_mean_action"] >= min_distance for r in rows)
    return moved, statistics.fmean(r["true_return_mean_action"] for r in rows)


def _fmt(value: object) -> object:
    return f"{value:.6g}" if isinstance(value, float) else value


def _write_csv(path: Path, rows: list[dict], columns: tuple[str, ...] | list[str]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(columns), lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: _fmt(row[k]) for k in columns})


def collect(study, results: Path) -> None:  # type: ignore[no-untyped-def]
    work = study.work
    rows: list[dict] = []
    curves_out = results / "curves"
    for vdir in sorted((work / "variants").iterdir()):
        for metrics_path in sorted((vdir / "metrics").glob("*.json")):
            metrics = json.loads(metrics_path.read_text())
            run = metrics_path.stem
            curve_path = vdir / "curves" / f"{run}.tsv"
            curve = read_curve(curve_path) if curve_path.exists() else None
            if curve_path.exists():
                (curves_out / vdir.name).mkdir(parents=True, exist_ok=True)
                shutil.copy(curve_path, curves_out / vdir.name / curve_path.name)
            rows.append(agent_row(vdir.name, metrics["approach"], metrics["agent"], metrics, curve))
    _write_csv(results / "agents.csv", rows, AGENT_COLUMNS)

    summary = []
    for variant in study.spec["variants"]:
        for approaches in (study.spec["approaches_a"], study.spec["approaches_b"]):
            sel = [r for r in rows if r["variant"] == variant and r["approach"] in approaches]
            if not sel:
                continue
            moved, true_return = criterion(sel)
            summary.append(
                {
                    "variant": variant,
                    "approaches": "+".join(approaches),
                    "n_agents": len(sel),
                    "n_moved_1m_mean_action": moved,
                    "true_return_mean_action": true_return,
                    "distance_mean_action_median": statistics.median(
                        r["distance_mean_action"] for r in sel
                    ),
                    "learned_return_end_mean": statistics.fmean(
                        r["learned_return_end"] for r in sel
                    ),
                }
            )
    stage_a = sorted(
        (s for s in summary if s["approaches"] == "+".join(study.spec["approaches_a"])),
        key=lambda s: (-s["n_moved_1m_mean_action"], -s["true_return_mean_action"]),
    )
    for rank, s in enumerate(stage_a, 1):
        s["rank_stage_a"] = rank
    for s in summary:
        s.setdefault("rank_stage_a", "")
    _write_csv(results / "summary.csv", summary, list(summary[0]) if summary else ["variant"])
    (results / "stage_a_ranking.json").write_text(json.dumps(stage_a, indent=2) + "\n")

    controls = []
    for cdir in sorted((work / "controls").iterdir()):
        for metrics_path in sorted((cdir / "metrics").glob("*.json")):
            metrics = json.loads(metrics_path.read_text())
            curve_path = cdir / "curves" / f"{metrics_path.stem}.tsv"
            curve = (
                read_curve(curve_path)
                if curve_path.exists() and curve_path.stat().st_size
                else None
            )
            if curve is not None and curve["timestep"].size:
                (curves_out / f"control_{cdir.name}").mkdir(parents=True, exist_ok=True)
                shutil.copy(curve_path, curves_out / f"control_{cdir.name}" / curve_path.name)
            else:
                curve = None
            row = agent_row(cdir.name, metrics["control"], metrics["agent"], metrics, curve)
            controls.append(row)
    cols = list(AGENT_COLUMNS)
    cols[0:2] = ["scale", "control"]
    _write_csv(
        results / "controls.csv",
        [{"scale": r["variant"], "control": r["approach"], **r} for r in controls],
        cols,
    )
    _probes(study, results)
    _figure(results, rows)
    shutil.copy(Path(__file__).with_name("study.yaml"), results / "study.yaml")
    print(f"{len(rows)} agents, {len(controls)} controls -> {results}")


PROBE_BEHAVIOURS = (
    "zero_action",
    "action_noise",
    "gait_forward",
    "gait_reversed",
    "demos_early",
    "demos_late",
    "demo_best",
)


def _probes(study, results: Path) -> None:  # type: ignore[no-untyped-def]
    """All probe rows with their variant, and per variant and approach the mean ĝ (over
    the three nets) of each behaviour and of the agents' own episodes under their net."""
    rows, summary = [], []
    for vdir in sorted((study.work / "variants").iterdir()):
        for path in sorted(vdir.glob("probe_*.csv")):
            approach = path.stem.removeprefix("probe_")
            with path.open() as fh:
                probe = list(csv.DictReader(fh))
            rows += [{"variant": vdir.name, **r} for r in probe]
            entry: dict = {"variant": vdir.name, "approach": approach}
            for b in PROBE_BEHAVIOURS:
                entry[f"g_{b}"] = statistics.fmean(
                    float(r["g_hat"]) for r in probe if r["behaviour"] == b
                )
            own = [
                float(r["g_hat"])
                for r in probe
                if r["behaviour"].startswith("agent:")
                and int(r["behaviour"].rsplit("_", 1)[1]) % 3 == int(r["net"].rsplit("_", 1)[1])
            ]
            entry["g_agents_own_net"] = statistics.fmean(own) if own else math.nan
            entry["forward_above_reversed"] = entry["g_gait_forward"] > entry["g_gait_reversed"]
            entry["best_demo_above_standstill"] = entry["g_demo_best"] > entry["g_zero_action"]
            entry["agents_above_best_demo"] = entry["g_agents_own_net"] > entry["g_demo_best"]
            summary.append(entry)
    if rows:
        _write_csv(results / "probe.csv", rows, list(rows[0]))
        _write_csv(results / "probe_summary.csv", summary, list(summary[0]))


def _figure(results: Path, rows: list[dict]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    variants = sorted({r["variant"] for r in rows})
    if not variants:
        return
    fig, axes = plt.subplots(
        len(variants), 2, figsize=(10, 2.2 * len(variants)), squeeze=False, sharex=True
    )
    for i, variant in enumerate(variants):
        for path in sorted((results / "curves" / variant).glob("*.tsv")):
            c = read_curve(path)
            axes[i][0].plot(c["timestep"], c["learned_return"], lw=0.6, label=path.stem)
            axes[i][1].plot(c["timestep"], c["distance"], lw=0.6, label=path.stem)
        axes[i][0].set_ylabel(variant, fontsize=7)
        axes[i][1].axhline(0.0, color="grey", lw=0.5)
    axes[0][0].set_title("learned return Σ r̂ per episode")
    axes[0][1].set_title("distance per episode (m)")
    axes[-1][0].set_xlabel("timestep")
    axes[-1][1].set_xlabel("timestep")
    axes[0][1].legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(results / "figure_curves.png", dpi=80)
    plt.close(fig)
