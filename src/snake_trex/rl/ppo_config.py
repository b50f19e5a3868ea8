"""PPO's hyperparameters (tables A.1 / A.2), validated without importing torch or SB3.

Every field is required: the values live in ``params.yaml`` (sections ``demonstrator``
and ``policy``), where each names its source; :mod:`snake_trex.rl.ppo` maps them to SB3.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, StrictInt, field_validator, model_validator

ALLOWED_N_ENVS = (1, 2, 4, 8)  # divide both the 2048-step batch and the 5000-step checkpoint


class PPOConfig(BaseModel):
    """Hyperparameters of tables A.1 / A.2 plus the set-up the thesis is silent on."""

    # strict types as snake_trex.config's sections (a quoted "1" is no int)
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)

    total_timesteps: int = Field(gt=0)
    n_steps_total: int = Field(gt=0)
    clip_range: float = Field(gt=0, allow_inf_nan=False)
    ent_coef: float = Field(ge=0, allow_inf_nan=False)
    n_epochs: int = Field(gt=0)
    learning_rate: float = Field(gt=0, allow_inf_nan=False)
    batch_size: int = Field(gt=0)
    gamma: float = Field(gt=0, le=1)
    gae_lambda: float = Field(ge=0, le=1)
    schedule: Literal["linear", "constant"]
    n_envs: int
    vec_env: Literal["dummy", "threads", "subproc"]
    update: Literal["torch", "numpy"]
    inference: Literal["torch", "numpy"]
    net_arch: tuple[StrictInt, ...] = Field(min_length=1, strict=False)
    log_std_init: float = Field(allow_inf_nan=False)
    vf_coef: float = Field(ge=0, allow_inf_nan=False)
    max_grad_norm: float = Field(gt=0, allow_inf_nan=False)
    clip_obs: float = Field(gt=0, allow_inf_nan=False)

    @field_validator("log_std_init")
    @classmethod
    def _std_in_float32(cls, value: float) -> float:
        """PPO's Gaussian policy starts at std ``exp(log_std_init)`` and computes its
        log-probabilities with the variance std², in float32 (SB3's ``log_std`` parameter,
        torch's Normal, the numpy actor): a variance below float32's smallest normal number
        or above its largest gives NaN log-probabilities from the first update (issue 29),
        so |log_std_init| must stay below about 43.6."""
        info = np.finfo(np.float32)
        log_variance = 2.0 * value
        if log_variance < np.log(float(info.tiny)):
            raise ValueError(
                f"the initial variance exp(2 x {value:g}) underflows float32 (below "
                f"{float(info.tiny):.3g}); PPO needs a normal positive variance"
            )
        if log_variance > np.log(float(info.max)):
            raise ValueError(
                f"the initial variance exp(2 x {value:g}) overflows float32; PPO needs a "
                "finite variance"
            )
        return value

    @model_validator(mode="after")
    def _check_batch(self) -> PPOConfig:
        if self.n_envs not in ALLOWED_N_ENVS:
            raise ValueError(f"n_envs: must be one of {ALLOWED_N_ENVS}, got {self.n_envs}")
        if self.n_steps_total % self.n_envs:
            raise ValueError(
                f"n_steps_total: {self.n_steps_total} is not divisible by n_envs={self.n_envs}"
            )
        if self.n_steps_total % self.batch_size:
            raise ValueError(
                f"batch_size: {self.batch_size} does not divide n_steps_total={self.n_steps_total}"
            )
        return self

    @property
    def n_steps(self) -> int:
        """Steps per environment per update: ``n_steps * n_envs`` = timesteps_per_actorbatch."""
        return self.n_steps_total // self.n_envs

    @classmethod
    def from_section(cls, section: BaseModel, **overrides: object) -> PPOConfig:
        """The PPO fields of a params section (``demonstrator`` or ``policy``)."""
        return cls(**{**section.model_dump(include=set(cls.model_fields)), **overrides})
