"""Figures 5.2, 5.4 and 5.5 of the thesis, regenerated from the pipeline's metrics."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from snake_trex.evaluation.selection import AgentResult
from snake_trex.io import atomic_write_text
from snake_trex.report.builders import DemonstrationStats
from snake_trex.report.tables import NET_COLUMN_NAMES

COLOURS = {"pair": "tab:blue", "triplet": "tab:orange", "naive_triplet": "tab:green"}
OTHER_COLOURS = ("tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")
"""Colours of approaches beyond the thesis' three (never one of :data:`COLOURS`)."""


def _label(approach: str) -> str:
    return NET_COLUMN_NAMES.get(approach, approach)


def _save(fig: plt.Figure, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=120, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    tmp.replace(path)


def figure_5_2(ranking: Mapping[str, Any], path: Path) -> None:
    """NDCG on training and extrapolation data per approach over seeds (figure 5.2)."""
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, split, title in ((axes[0], "train", "training"), (axes[1], "test", "extrapolation")):
        ref = ranking["reference"][split]
        for i, (approach, nets) in enumerate(ranking["nets"].items()):
            values = [v[f"ndcg_{split}"] for v in nets.values()]
            ax.scatter([i] * len(values), values, color=COLOURS.get(approach), zorder=3)
            ax.bar(i, np.mean(values), color=COLOURS.get(approach), alpha=0.35)
        ax.axhline(ref["random_mean"], color="grey", ls="--", label="random (mean)")
        ax.axhline(ref["worst"], color="black", ls=":", label="worst")
        names = list(ranking["nets"])
        ax.set_xticks(range(len(names)), [_label(a) for a in names])
        ax.set_title(f"{title} data, N = {ref['n']}")
        ax.set_ylim(min(ref["worst"], 0.6) - 0.02, 1.01)
    axes[0].set_ylabel("NDCG")
    axes[1].legend(loc="lower right")
    _save(fig, path)


def figure_5_4(
    agents: Mapping[str, Mapping[int, AgentResult]], demos: DemonstrationStats, path: Path
) -> None:
    """Distance against power efficiency per agent and approach (figure 5.4)."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for approach, results in agents.items():
        xs = [r.power_reward for r in results.values()]
        ys = [r.distance for r in results.values()]
        ax.scatter(xs, ys, label=_label(approach), color=COLOURS.get(approach))
    ax.axvline(demos.power_mean, color="grey", ls=":", label="demonstrations (mean)")
    ax.axhline(demos.distance_mean, color="grey", ls=":")
    ax.set_xlabel("cumulative power efficiency ĝ^{r_p}")
    ax.set_ylabel("cumulative distance ĝ^d (m)")
    ax.legend()
    _save(fig, path)


def figure_5_5(ranking: Mapping[str, Any], path: Path) -> None:
    """Ground-truth against predicted return over checkpoint index (figure 5.5)."""
    approaches = list(ranking["nets"])
    fig, axes = plt.subplots(len(approaches), 1, figsize=(8, 3 * len(approaches)), sharex=True)
    axes = np.atleast_1d(axes)
    index = np.asarray(ranking["timesteps"])
    truth = np.asarray(ranking["ground_truth_returns"])
    n_train = ranking["reference"]["train"]["n"]
    for ax, approach in zip(axes, approaches, strict=True):
        seed, values = next(iter(ranking["nets"][approach].items()))
        ax.scatter(index, truth, s=6, color="black", label="ground truth")
        ax.set_ylabel("ground-truth return")
        twin = ax.twinx()
        twin.scatter(
            index,
            values["predicted_returns"],
            s=6,
            color=COLOURS.get(approach),
            label=f"{_label(approach)} (seed {seed})",
        )
        twin.set_ylabel("predicted return")
        ax.axvline((index[n_train - 1] + index[n_train]) / 2, color="grey", ls="--")
        ax.set_title(f"{_label(approach)}, seed {seed}")
    axes[-1].set_xlabel("checkpoint timestep t_i (dashed: end of the training set)")
    _save(fig, path)


def write_figures(
    ranking: Mapping[str, Any],
    agents: Mapping[str, Mapping[int, AgentResult]],
    demos: DemonstrationStats,
    directory: Path,
) -> list[Path]:
    paths = [directory / f"figure_5_{n}.png" for n in (2, 4, 5)]
    figure_5_2(ranking, paths[0])
    figure_5_4(agents, demos, paths[1])
    figure_5_5(ranking, paths[2])
    return paths


def write_figure_index(directory: Path, paths: list[Path]) -> None:
    """``README.md`` of the figures directory, showing every figure."""
    atomic_write_text(directory / "README.md", _figure_index(paths))


def _figure_index(paths: list[Path]) -> str:
    lines = ["# Regenerated figures", ""]
    lines += [f"![{p.stem}]({p.name})" for p in paths]
    return "\n".join(lines) + "\n"


def figure_learning_curves(
    curves: Mapping[str, Mapping[str, np.ndarray]],
    controls: Mapping[str, Mapping[str, np.ndarray]],
    approach: str,
    path: Path,
) -> None:
    """Learned vs ground-truth return (and distance) per episode over training, all agents.

    ``curves`` maps agent names to learning curves (:mod:`snake_trex.rl.curves`);
    ``controls`` adds the ground-truth control's curve as a reference.
    """
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.4))
    for name, c in sorted(curves.items()):
        t = c["timestep"] / 1e6
        axes[0].plot(t, c["learned_return"], lw=0.7, label=name)
        axes[1].plot(t, c["ground_truth_return"], lw=0.7, label=name)
        axes[2].plot(t, c["distance"], lw=0.7, label=name)
    for name, c in sorted(controls.items()):
        t = c["timestep"] / 1e6
        axes[1].plot(t, c["ground_truth_return"], "k--", lw=0.8, label=f"control: {name}")
        axes[2].plot(t, c["distance"], "k--", lw=0.8, label=f"control: {name}")
    axes[0].set_title(f"{_label(approach)}: learned return Σ r̂ (before normalisation)")
    axes[1].set_title("ground-truth return Σ r (eq. 2.30a)")
    axes[2].set_title("distance per episode (m)")
    axes[2].axhline(0.0, color="grey", lw=0.5)
    for ax in axes:
        ax.set_xlabel("timestep (millions)")
    axes[2].legend(fontsize=6)
    _save(fig, path)


def figure_reward_probe(rows: list[Mapping[str, Any]], path: Path) -> None:
    """ĝ of every behaviour per approach (mean over seeds) against its distance."""
    approaches = sorted({r["net"].rsplit("_", 1)[0] for r in rows})
    fig, axes = plt.subplots(
        1, len(approaches), figsize=(4.6 * len(approaches), 3.8), squeeze=False
    )
    for ax, approach in zip(axes[0], approaches, strict=True):
        mine = [r for r in rows if r["net"].rsplit("_", 1)[0] == approach]
        behaviours = sorted({r["behaviour"] for r in mine})
        for b in behaviours:
            sel = [r for r in mine if r["behaviour"] == b]
            g = float(np.mean([r["g_hat"] for r in sel]))
            d = float(sel[0]["distance"])
            agent = b.startswith("agent:")
            ax.scatter(d, g, s=12 if agent else 30, c="grey" if agent else "tab:red")
            if not agent:
                ax.annotate(b, (d, g), fontsize=6, xytext=(2, 2), textcoords="offset points")
        ax.set_title(f"R̂ of {_label(approach)} (mean over seeds)")
        ax.set_xlabel("distance of the behaviour (m)")
        ax.set_ylabel("ĝ = Σ r̂ over the episode")
        ax.axvline(0.0, color="grey", lw=0.5)
    _save(fig, path)


def figure_study_curves(
    variants: Mapping[str, Mapping[str, Mapping[str, np.ndarray]]], path: Path
) -> None:
    """Study 2 (docs/rl.md): one row per finished variant, the learned and ground-truth
    return and the distance per episode over training of its agents (solid) and of its
    ground-truth controls (dashed). ``variants[variant][name]``: a learning curve; names
    starting with ``ground_truth`` are the controls."""
    names = list(variants)
    fig, axes = plt.subplots(len(names), 3, figsize=(13, 2.6 * len(names)), squeeze=False)
    for row, variant in zip(axes, names, strict=True):
        for name, c in sorted(variants[variant].items()):
            t = c["timestep"] / 1e6
            control = name.startswith("ground_truth")
            style = {"ls": "--", "color": "k", "lw": 0.7} if control else {"lw": 0.7}
            if not control:
                row[0].plot(t, c["learned_return"], label=name, **style)
            row[1].plot(t, c["ground_truth_return"], label=name, **style)
            row[2].plot(t, c["distance"], label=name, **style)
        row[0].set_title(f"{variant}: learned return Σ r̂", fontsize=9)
        row[1].set_title("ground-truth return Σ r (dashed: ground-truth control)", fontsize=9)
        row[2].set_title("distance per episode (m)", fontsize=9)
        row[2].axhline(0.0, color="grey", lw=0.5)
        row[0].legend(fontsize=6)
    for ax in axes[-1]:
        ax.set_xlabel("timestep (millions)")
    fig.tight_layout()
    _save(fig, path)


def figure_performance_profiles(profiles: Mapping[str, Any], path: Path, title: str) -> None:
    """Performance profiles of normalised scores (Agarwal et al. 2021, drawn by rliable's
    ``plot_performance_profiles``): per approach, the fraction of its agents with a score
    above τ and its bootstrap band. ``profiles``: approach -> a
    :class:`snake_trex.evaluation.intervals.Profile`, all on one τ grid."""
    from snake_trex.report.profile_figure import performance_profile_png

    names = list(profiles)
    png = performance_profile_png(
        profiles,
        title,
        labels={n: _label(n) for n in names},
        colours={n: COLOURS.get(n, OTHER_COLOURS[i % 6]) for i, n in enumerate(names)},
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    tmp.write_bytes(png)
    tmp.replace(path)
