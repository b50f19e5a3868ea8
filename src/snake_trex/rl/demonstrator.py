"""The demonstrator: PPO on the ground-truth reward with checkpoints (section 4.1, step 1).

Trains for table A.1's 1.5 M timesteps under the target-velocity curriculum and saves
a checkpoint every 5,000 timesteps (300 in all), each with its observation statistics.
Checkpoints are written into ``<out>.partial`` and the directory is renamed to ``<out>``
only when training has finished, so an interrupted run leaves no half-written output
and simply restarts. The learning curve (:mod:`snake_trex.rl.curves`) is written beside
the checkpoints as ``curve.tsv``.
"""

from __future__ import annotations

import logging
import shutil
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.vec_env import VecNormalize

from snake_trex.envs.curriculum import TargetVelocityCurriculum
from snake_trex.rl.checkpoints import Checkpoint, save_checkpoint
from snake_trex.rl.curves import LearningCurveCallback
from snake_trex.rl.ppo import PPOConfig, make_ppo, make_vec_env

log = logging.getLogger(__name__)

CURVE_FILE = "curve.tsv"
"""The demonstrator's learning curve, beside its checkpoints (docs/rl.md)."""


@dataclass(frozen=True)
class DemonstratorResult:
    checkpoints: list[Checkpoint]
    wall_time_s: float
    timesteps: int


class CheckpointCallback(BaseCallback):
    """Saves the policy and VecNormalize statistics whenever a multiple of ``every`` is hit."""

    def __init__(self, directory: Path, every: int, vec_normalize: VecNormalize) -> None:
        super().__init__()
        self.directory = directory
        self.every = every
        self.vec_normalize = vec_normalize
        self.saved: list[Checkpoint] = []
        self._last_log = time.perf_counter()

    def _on_step(self) -> bool:
        t = self.num_timesteps
        if t % self.every == 0:
            self.saved.append(save_checkpoint(self.model, self.vec_normalize, self.directory, t))
            if len(self.saved) % 10 == 0:
                self._log_progress(t)
        return True

    def _log_progress(self, t: int) -> None:
        buf = list(self.model.ep_info_buffer or [])
        ret = np.mean([e["r"] for e in buf]) if buf else float("nan")
        dist = [e["episode_distance"] for e in buf if "episode_distance" in e]
        now = time.perf_counter()
        log.info(
            "t=%d  checkpoints=%d  recent episodes: return %.1f, distance %.2f m  (%.0f s)",
            t,
            len(self.saved),
            ret,
            np.mean(dist) if dist else float("nan"),
            now - self._last_log,
        )
        self._last_log = now


def train_demonstrator(
    out_dir: Path,
    config: PPOConfig,
    seed: int,
    checkpoint_every: int = 5000,
    curriculum: TargetVelocityCurriculum | None = None,
    env_kwargs: dict | None = None,
    progress: bool = False,
) -> DemonstratorResult:
    """Train the ground-truth PPO demonstrator, checkpointing every ``checkpoint_every`` steps."""
    if checkpoint_every % config.n_envs:
        raise ValueError(
            f"checkpoint_every: {checkpoint_every} is not a multiple of n_envs={config.n_envs}"
        )
    curriculum = curriculum or TargetVelocityCurriculum()
    # the environments first: a task that cannot be made (TaskError) leaves no directory
    venv = make_vec_env(config.n_envs, env_kwargs, curriculum, config.vec_env)
    out_dir = Path(out_dir)
    partial = out_dir.with_name(out_dir.name + ".partial")
    shutil.rmtree(partial, ignore_errors=True)
    partial.mkdir(parents=True)

    vec_normalize = VecNormalize(
        venv, norm_obs=True, norm_reward=False, clip_obs=config.clip_obs, gamma=config.gamma
    )
    model = make_ppo(vec_normalize, config, seed)
    callback = CheckpointCallback(partial, checkpoint_every, vec_normalize)
    curve = LearningCurveCallback(partial / CURVE_FILE, config.total_timesteps, "demonstrator")
    log.info(
        "demonstrator: %d timesteps, %d envs, seed %d", config.total_timesteps, config.n_envs, seed
    )
    start = time.perf_counter()
    model.learn(
        total_timesteps=config.total_timesteps,
        callback=CallbackList([callback, curve]),
        progress_bar=progress,
    )
    wall = time.perf_counter() - start
    curve.save()
    vec_normalize.close()
    if out_dir.exists():
        shutil.rmtree(out_dir)
    partial.rename(out_dir)
    checkpoints = [
        Checkpoint(c.timestep, out_dir / c.model_path.name, out_dir / c.vecnormalize_path.name)
        for c in callback.saved
    ]
    log.info("demonstrator: %d checkpoints in %.0f s", len(checkpoints), wall)
    return DemonstratorResult(checkpoints, wall, model.num_timesteps)
