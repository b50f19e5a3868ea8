"""Figures 5.2, 5.4 and 5.5 of the thesis, regenerated from the pipeline's metrics."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from snake_trex.report import DemonstrationStats
from snake_trex.selection import AgentResult
from snake_trex.tables import NET_COLUMN_NAMES, atomic_write_text

COLOURS = {"pair": "tab:blue", "triplet": "tab:orange", "naive_triplet": "tab:green"}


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
    atomic_write_text(directory / "README.md", _figure_index(paths))
    return paths


def _figure_index(paths: list[Path]) -> str:
    lines = ["# Regenerated figures", ""]
    lines += [f"![{p.stem}]({p.name})" for p in paths]
    return "\n".join(lines) + "\n"
