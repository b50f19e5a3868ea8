"""Configs for tests and benchmarks, built from the repository's ``params.yaml``.

The validation models have no defaults (``params.yaml`` is the one source of every
value), so a test that needs "the thesis' settings, but only 2 epochs" starts from
``params.yaml`` and overrides what it changes.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

from snake_trex.config import Params, load_params
from snake_trex.preference.train_config import TrainConfig
from snake_trex.rl.ppo_config import PPOConfig

PARAMS_PATH = Path(__file__).resolve().parents[3] / "params.yaml"


@cache
def paper_params() -> Params:
    """The validated paper-scale ``params.yaml`` of this repository."""
    return load_params(PARAMS_PATH)


def train_config(**overrides: object) -> TrainConfig:
    """``reward_net``'s training settings with ``overrides``."""
    return TrainConfig(**{**paper_params().reward_net.train_config().model_dump(), **overrides})


def ppo_config(section: str = "policy", **overrides: object) -> PPOConfig:
    """``demonstrator``'s or ``policy``'s PPO settings with ``overrides``."""
    return PPOConfig.from_section(getattr(paper_params(), section), **overrides)
