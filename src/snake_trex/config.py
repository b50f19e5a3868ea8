"""The pipeline's parameters (``params.yaml``), validated once when a stage starts.

Every section is a pydantic model with ``extra="forbid"``: an unknown key, a wrong type
or an out-of-range value raises :class:`ConfigError` naming the file and the key (e.g.
``params.yaml: demonstrator.total_timesteps: Input should be greater than 0``) before
any work is done. The values and their sources are documented in ``params.yaml``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from snake_trex.rl.ppo import PPOConfig


class ConfigError(ValueError):
    """``params.yaml`` is missing, not YAML, or has a bad key or value."""


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class EnvParams(_Section):
    """Section 2.4 and eqs. 2.28a-2.30a."""

    episode_length: int = Field(1000, gt=0)
    timestep: float = Field(0.01, gt=0)
    frame_skip: int = Field(5, gt=0)
    a1: float = Field(0.2, gt=0)
    a2: float = Field(0.2, gt=0)
    b1: float = Field(0.6, gt=0)
    r_max: float = Field(1.0, gt=0)

    def kwargs(self) -> dict[str, Any]:
        return self.model_dump()


class CurriculumParams(_Section):
    warmup_episodes: int = Field(100, ge=0)
    warmup_velocity: float = Field(0.1, ge=0)
    cycle: tuple[float, ...] = (0.05, 0.10, 0.15, 0.20, 0.25)


class DemonstratorParams(PPOConfig):
    """Table A.1 plus the checkpointing of section 4.1."""

    seed: int = Field(0, ge=0)
    checkpoint_every: int = Field(5000, gt=0)
    curriculum: CurriculumParams


class RolloutParams(_Section):
    """Section 4.1 steps 2-4: one episode per checkpoint."""

    steps: int = Field(1000, gt=0)
    target_velocity: float = Field(0.1, ge=0)
    deterministic: bool = False
    seed: int = Field(0, ge=0)


class DataParams(_Section):
    """Section 4.1: split and sub-trajectories."""

    n_train: int = Field(200, gt=0)
    n_test: int = Field(100, gt=0)
    n_sub: int = Field(100, gt=0)
    sub_len: int = Field(50, gt=0)


APPROACH_NAMES = ("pair", "triplet", "naive_triplet")


class RewardNetParams(_Section):
    """Section 4.3 and table A.3."""

    approaches: tuple[str, ...] = APPROACH_NAMES
    seeds: tuple[int, ...] = (0, 1, 2)
    split_ratio: float = Field(0.9, gt=0, lt=1)
    epochs: int = Field(15, gt=0)
    lr: float = Field(5e-5, gt=0)
    optimizer: Literal["adam"] = "adam"
    batch_size: int = Field(64, gt=0)
    loss: str = "thesis_bce"
    keep: Literal["best_val_loss", "last"] = "best_val_loss"
    matmul_precision: Literal["medium", "highest"] = "medium"
    input_normalization: Literal["none", "zscore"]
    weight_decay: float = Field(ge=0)

    @field_validator("approaches")
    @classmethod
    def _known_approaches(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        from snake_trex.approaches import APPROACHES

        unknown = [a for a in value if a not in APPROACHES]
        if unknown:
            raise ValueError(f"unknown approach(es) {unknown}; known: {sorted(APPROACHES)}")
        return value

    @field_validator("seeds")
    @classmethod
    def _distinct_seeds(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return _check_seeds(value)

    @field_validator("loss")
    @classmethod
    def _known_loss(cls, value: str) -> str:
        from snake_trex.losses import LOSSES

        if value not in LOSSES:
            raise ValueError(f"unknown loss {value!r}; known: {sorted(LOSSES)}")
        return value

    def train_config(self) -> Any:
        from snake_trex.preference_training import TrainConfig

        return TrainConfig(
            split_ratio=self.split_ratio,
            epochs=self.epochs,
            lr=self.lr,
            batch_size=self.batch_size,
            loss=self.loss,
            keep=self.keep,
            matmul_precision=self.matmul_precision,
            input_normalization=self.input_normalization,
            weight_decay=self.weight_decay,
        )


class PolicyParams(PPOConfig):
    """Table A.2 and section 5.2, and the choices the thesis leaves open (docs/rl.md)."""

    total_timesteps: int = Field(1_000_000, gt=0)
    agents: tuple[int, ...] = (0, 1, 2, 3, 4)
    normalize_reward: bool = True
    min_distance: float = Field(1.0, ge=0)
    reward_ensemble: Literal["single", "mean", "lower_bound"]
    ensemble_std_weight: float = Field(ge=0, allow_inf_nan=False)
    reward_bound: Literal["none", "demonstrations"]
    ctrl_cost: float = Field(ge=0, allow_inf_nan=False)
    evaluation_seeds: tuple[int, ...] = Field(min_length=5)
    table_protocol: Literal["mean_action", "sampled"]

    @field_validator("agents", "evaluation_seeds")
    @classmethod
    def _distinct_non_negative(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return _check_seeds(value)


CONTROL_KINDS = ("untrained", "untrained_log_std_0", "ground_truth")
"""Controls: an untrained agent at our initial std and at PPO1's std 1.0, and one
trained on the ground-truth reward for ``policy.total_timesteps``."""


class ControlParams(_Section):
    """The control agents of docs/rl.md, trained and evaluated by the policy stages' code."""

    kinds: tuple[Literal["untrained", "untrained_log_std_0", "ground_truth"], ...]
    seed: int = Field(ge=0)

    @field_validator("kinds")
    @classmethod
    def _distinct(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(value)) != len(value):
            raise ValueError(f"duplicate entries {list(value)}")
        return value


def _check_seeds(value: tuple[int, ...]) -> tuple[int, ...]:
    """Seeds and indices must be distinct and >= 0 (DVC collapses duplicate matrix entries)."""
    if any(v < 0 for v in value):
        raise ValueError(f"entries must be >= 0, got {list(value)}")
    if len(set(value)) != len(value):
        raise ValueError(f"entries must be distinct, got {list(value)}")
    return value


class EvaluationParams(_Section):
    """Sections 5.1 and 5.3."""

    random_permutations: int = Field(10_000, gt=0)
    random_seed: int = Field(0, ge=0)


class Params(_Section):
    env: EnvParams
    demonstrator: DemonstratorParams
    rollout: RolloutParams
    data: DataParams
    reward_net: RewardNetParams
    policy: PolicyParams
    controls: ControlParams
    evaluation: EvaluationParams


def _format(err: ValidationError, source: str) -> str:
    lines = []
    for e in err.errors():
        key = ".".join(str(p) for p in e["loc"]) or "<root>"
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            msg = "unknown key"
        lines.append(f"{source}: {key}: {msg}")
    return "\n".join(lines)


def parse_params(data: Any, source: str = "params") -> Params:
    """Validate a parsed mapping; :class:`ConfigError` names every bad key."""
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping of sections, got {type(data).__name__}")
    try:
        return Params.model_validate(data)
    except ValidationError as err:
        raise ConfigError(_format(err, source)) from None


def load_params(path: str | Path = "params.yaml") -> Params:
    """Read and validate ``params.yaml``."""
    return parse_params(read_yaml(path), str(path))


def merge_overrides(base: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """``base`` with ``overrides`` applied recursively (mappings merge, other values replace)."""
    merged = dict(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge_overrides(merged[key], value)
        else:
            merged[key] = value
    return merged


def read_yaml(path: str | Path) -> Any:
    """Parse a YAML file; :class:`ConfigError` naming the file if missing or malformed."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"{path}: parameter file does not exist")
    try:
        return yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise ConfigError(f"{path}: not valid YAML: {err}") from None
