"""Demonstrator checkpoints: one PPO policy and its observation statistics per file pair.

A checkpoint taken at timestep t is ``ckpt_<t:08d>.zip`` (the SB3 model) beside
``ckpt_<t:08d>.vecnormalize.pkl`` (the running observation mean/std of
``VecNormalize``), so every checkpoint is loadable on its own.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from snake_trex.io import atomic_save

_NAME = re.compile(r"^ckpt_(\d{8})\.zip$")


class CheckpointFileError(ValueError):
    """A checkpoint's model ``.zip`` or ``.vecnormalize.pkl`` is missing or unreadable."""


@dataclass(frozen=True)
class Checkpoint:
    timestep: int
    model_path: Path
    vecnormalize_path: Path


def checkpoint_paths(directory: Path, timestep: int) -> Checkpoint:
    stem = directory / f"ckpt_{timestep:08d}"
    return Checkpoint(timestep, stem.with_suffix(".zip"), Path(f"{stem}.vecnormalize.pkl"))


def save_checkpoint(
    model: PPO, vec_normalize: VecNormalize, directory: Path, timestep: int
) -> Checkpoint:
    """Write both files of a checkpoint atomically (temp file + rename)."""
    ckpt = checkpoint_paths(directory, timestep)
    atomic_save(ckpt.model_path, model.save)
    atomic_save(ckpt.vecnormalize_path, vec_normalize.save)
    return ckpt


def list_checkpoints(directory: Path) -> list[Checkpoint]:
    """All complete checkpoints in ``directory``, ordered by timestep."""
    if not directory.is_dir():
        raise FileNotFoundError(f"{directory}: checkpoint directory does not exist")
    found = []
    for entry in directory.iterdir():
        match = _NAME.match(entry.name)
        if match:
            ckpt = checkpoint_paths(directory, int(match.group(1)))
            if ckpt.vecnormalize_path.is_file():
                found.append(ckpt)
    return sorted(found, key=lambda c: c.timestep)


def load_checkpoint(
    ckpt: Checkpoint, venv: VecEnv | None = None, env_kwargs: dict | None = None
) -> tuple[PPO, VecNormalize]:
    """Load a checkpoint's policy and its frozen observation normalisation around ``venv``.

    ``venv`` defaults to one ground-truth environment of ``env_kwargs`` (its ``task``;
    the snake by default; with its ``time_feature``, as the policy was trained). A
    checkpoint whose observation or action shapes are not the environment's (one of
    another task, or trained with the time feature for one without) raises
    :class:`CheckpointFileError`; the
    statistics are not updated (``training=False``), as for evaluation.
    """
    from snake_trex.rl.ppo import make_vec_env

    for path in (ckpt.model_path, ckpt.vecnormalize_path):
        if not path.is_file():
            raise CheckpointFileError(f"{path}: checkpoint file is missing")
    # the environment before the files are read: a task that cannot be made (TaskError)
    # is the params' error, whatever the checkpoint holds
    base = venv if venv is not None else make_vec_env(1, env_kwargs)
    try:
        model = PPO.load(ckpt.model_path, device="cpu")
    except Exception as err:
        raise CheckpointFileError(
            f"{ckpt.model_path}: not a readable SB3 PPO model ({type(err).__name__})"
        ) from None
    for kind in ("observation", "action"):
        have = tuple(getattr(model, f"{kind}_space").shape)
        need = tuple(getattr(base, f"{kind}_space").shape)
        if have != need:
            task = (env_kwargs or {}).get("task", "snake")
            timed = (env_kwargs or {}).get("time_feature", False)
            what = f"{task}'s with the time feature" if timed else f"{task}'s"
            raise CheckpointFileError(
                f"{ckpt.model_path}: a policy for {kind}s of shape {have}, but {what} are "
                f"{need} (a checkpoint of another task, or of another env.time_feature?)"
            )
    try:
        vec_normalize = VecNormalize.load(str(ckpt.vecnormalize_path), base)
    except Exception as err:  # pickle, EOF, attribute and shape errors alike
        raise CheckpointFileError(
            f"{ckpt.vecnormalize_path}: not a readable VecNormalize file ({type(err).__name__})"
        ) from None
    vec_normalize.training = False
    vec_normalize.norm_reward = False
    return model, vec_normalize


__all__ = [
    "Checkpoint",
    "CheckpointFileError",
    "checkpoint_paths",
    "list_checkpoints",
    "load_checkpoint",
    "save_checkpoint",
]
