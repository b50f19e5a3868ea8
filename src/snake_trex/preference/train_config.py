"""PrefNet training hyperparameters (section 4.3, table A.3), validated without torch.

Every value is required: they come from ``params.yaml`` (section ``reward_net``), where
each names its source; :func:`snake_trex.preference.training.train_prefnet` uses them.
"""

from __future__ import annotations

from typing import Literal, get_args

from pydantic import BaseModel, ConfigDict, Field, StrictStr, field_validator

from snake_trex.envs.input_groups import check_group_names

RewardInputs = Literal["observation", "observation_action", "transition"]
REWARD_INPUTS: tuple[str, ...] = get_args(RewardInputs)
"""Values of ``reward_net.inputs``: what R̂ reads of one step ``(s, a, s')``
(:mod:`snake_trex.preference.reward_inputs`): the reached observation s' (the thesis),
s' and the step's action a (T-REX's ``include_action``), or the transition (s, s')."""


class TrainConfig(BaseModel):
    """Hyperparameters of PrefNet training (table A.3 and the choices it is silent on)."""

    # strict types as snake_trex.config's sections (a quoted "1" is no int)
    model_config = ConfigDict(frozen=True, extra="forbid", strict=True)

    split_ratio: float = Field(gt=0.0, lt=1.0, description="train fraction of the tuples")
    epochs: int = Field(ge=1)
    lr: float = Field(gt=0.0, allow_inf_nan=False, description="Adam learning rate")
    batch_size: int = Field(ge=1, description="tuples per Adam step")
    loss: str = Field(description="name in snake_trex.preference.losses.LOSSES")
    keep: Literal["best_val_loss", "last"]
    input_normalization: Literal["none", "zscore"] = Field(
        description="z-score PrefNet's inputs with the mean/std of the dataset's states "
        "(saved with the net); the thesis is silent"
    )
    weight_decay: float = Field(
        ge=0.0, allow_inf_nan=False, description="Adam's L2 weight decay (T-REX's nets: 0.01)"
    )
    matmul_precision: Literal["highest", "medium"] = Field(
        description="torch.set_float32_matmul_precision during training; 'medium' lets "
        "oneDNN use bfloat16 products (AMX) on CPUs that have them, 'highest' is plain "
        "float32"
    )
    eval_batch_size: int = Field(1024, ge=1, description="tuples per validation forward")
    inputs: RewardInputs = Field(
        description="what R̂ reads of a step (s, a, s'): observation (s', the thesis), "
        "observation_action (s', a; T-REX's include_action) or transition (s, s')"
    )
    masked_inputs: tuple[StrictStr, ...] = Field(
        strict=False,
        description="the snake's input groups (snake_trex.envs.input_groups) R̂ must not "
        "depend on: PrefNet's input mask (issue 20 (g)), applied to every observation of "
        "its inputs (both of a transition), never to the action; () is the thesis' net",
    )

    @field_validator("masked_inputs")
    @classmethod
    def _known_groups(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        check_group_names(value)
        return value
