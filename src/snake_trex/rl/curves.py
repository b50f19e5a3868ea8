"""Learning curves of every PPO run, and progress in the stage's log.

One row per finished episode of the training environments (columns in
:data:`CURVE_COLUMNS`): the learned return Σ r̂ before any normalisation (empty for
runs on the ground-truth reward), the ground-truth return Σ r (eq. 2.30a), the distance
Σ d, the power reward Σ r^p (eq. 2.29a), the target velocity of the episode and the
policy's mean action std. Read together they show whether an agent optimises R̂ and
whether that moves the snake (docs/rl.md). The file is a TSV, written once at the end of
training (atomically) and declared as ``dvc plots``; rows carry no wall time, so the same
run gives the same bytes.
"""

from __future__ import annotations

import logging
import math
import time
from pathlib import Path

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback

log = logging.getLogger(__name__)

CURVE_COLUMNS = (
    "timestep",
    "episode",
    "target_velocity",
    "learned_return",
    "ground_truth_return",
    "distance",
    "power_reward",
    "action_std",
)


def format_curve(rows: list[dict[str, float]]) -> str:
    """The TSV text of curve rows (header first; NaN as an empty cell)."""
    lines = ["\t".join(CURVE_COLUMNS)]
    for row in rows:
        cells = []
        for key in CURVE_COLUMNS:
            value = row.get(key, math.nan)
            if isinstance(value, int):
                cells.append(str(value))
            else:
                cells.append("" if math.isnan(value) else f"{value:.6g}")
        lines.append("\t".join(cells))
    return "\n".join(lines) + "\n"


def read_curve(path: Path) -> dict[str, np.ndarray]:
    """Columns of a curve TSV as float arrays (empty cells as NaN); ValueError naming the file."""
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as err:
        raise ValueError(f"{path}: cannot read learning curve ({err.strerror})") from None
    if not lines or tuple(lines[0].split("\t")) != CURVE_COLUMNS:
        raise ValueError(f"{path}: not a learning curve (expected header {CURVE_COLUMNS})")
    try:
        values = [[float(c) if c else math.nan for c in line.split("\t")] for line in lines[1:]]
    except ValueError:
        raise ValueError(f"{path}: learning curve has a non-numeric cell") from None
    if any(len(v) != len(CURVE_COLUMNS) for v in values):
        raise ValueError(f"{path}: learning curve rows have the wrong number of cells")
    table = np.array(values, dtype=float).reshape(-1, len(CURVE_COLUMNS))
    return {key: table[:, i] for i, key in enumerate(CURVE_COLUMNS)}


class LearningCurveCallback(BaseCallback):
    """Record one curve row per finished episode; log progress every ``log_every`` steps."""

    def __init__(
        self, path: Path | None, total_timesteps: int, label: str, log_every: int = 50_000
    ) -> None:
        super().__init__()
        self.path = path
        self.total_timesteps = total_timesteps
        self.label = label
        self.log_every = log_every
        self.rows: list[dict[str, float]] = []
        self._next_log = log_every
        self._start = time.perf_counter()

    def _on_training_start(self) -> None:
        self._start = time.perf_counter()

    def _on_step(self) -> bool:
        infos = self.locals.get("infos", ())
        finished = [info for info in infos if "episode" in info]
        if finished:
            std = float(torch.exp(self.model.policy.log_std.detach()).mean())
            for info in finished:
                ep = info["episode"]
                self.rows.append(
                    {
                        "timestep": int(self.num_timesteps),
                        "episode": len(self.rows),
                        "target_velocity": float(info.get("target_velocity", math.nan)),
                        "learned_return": float(info.get("episode_learned_return", math.nan)),
                        "ground_truth_return": float(ep["r"]),
                        "distance": float(ep.get("episode_distance", math.nan)),
                        "power_reward": float(ep.get("episode_power_reward", math.nan)),
                        "action_std": std,
                    }
                )
        if self.num_timesteps >= self._next_log:
            self._next_log += self.log_every
            self._log_progress()
        return True

    def _log_progress(self) -> None:
        t = self.num_timesteps
        elapsed = time.perf_counter() - self._start
        eta = elapsed / max(t, 1) * max(self.total_timesteps - t, 0)
        recent = self.rows[-16:]

        def mean(key: str) -> float:
            values = [r[key] for r in recent if not math.isnan(r[key])]
            return float(np.mean(values)) if values else math.nan

        log.info(
            "%s: %d/%d timesteps (%.0f %%), recent episodes: learned %.1f, true %.1f, "
            "distance %.2f m; %.0f s elapsed, ETA %.0f s",
            self.label,
            t,
            self.total_timesteps,
            100.0 * t / self.total_timesteps,
            mean("learned_return"),
            mean("ground_truth_return"),
            mean("distance"),
            elapsed,
            eta,
        )

    def save(self) -> None:
        """Write the curve (if a path was given), atomically."""
        if self.path is None:
            return
        from snake_trex.io import atomic_write_text

        atomic_write_text(self.path, format_curve(self.rows))
