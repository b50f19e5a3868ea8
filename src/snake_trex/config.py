"""The pipeline's parameters (``params.yaml``), validated once when a stage starts.

Every section is a pydantic model with ``extra="forbid"`` and no defaults: ``params.yaml``
is the one source of every value (each names its source there). An unknown or missing
key, a wrong type or an out-of-range value raises :class:`ConfigError` naming the file
and the key (e.g. ``params.yaml: demonstrator.total_timesteps: Input should be greater
than 0``) before any work is done. Validating imports neither torch, SB3 nor MuJoCo;
the names of approaches and losses, which live in the preference-learning registries,
are checked by :func:`snake_trex.preference.approaches.check_names` (``repro params``
and the stages that use them).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    StrictFloat,
    StrictInt,
    StrictStr,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)

from snake_trex import io
from snake_trex.io import validation_messages
from snake_trex.preference.train_config import TrainConfig
from snake_trex.rl.ppo_config import PPOConfig


class ConfigError(ValueError):
    """``params.yaml`` is missing, not YAML, or has a bad key or value."""


class _Section(BaseModel):
    # strict: a quoted "1" is not an int and "0.1" not a float; YAML lists still give the
    # tuple fields (strict=False on the container, strict element types)
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


def _check_seeds(value: tuple[int, ...]) -> tuple[int, ...]:
    """Seeds and indices must be distinct and >= 0 (DVC collapses duplicate matrix entries)."""
    if not value:
        raise ValueError("needs at least one entry")
    if any(v < 0 for v in value):
        raise ValueError(f"entries must be >= 0, got {list(value)}")
    if len(set(value)) != len(value):
        raise ValueError(f"entries must be distinct, got {list(value)}")
    return value


SNAKE_ENV_KEYS = ("episode_length", "timestep", "frame_skip", "a1", "a2", "b1", "r_max")
"""The snake's keys of ``env`` (section 2.4); a standard task takes none of them."""


class EnvParams(_Section):
    """The task (:mod:`snake_trex.envs.tasks`): ``snake`` with section 2.4 and eqs.
    2.28a-2.30a, or a Gymnasium MuJoCo id (``HalfCheetah-v5``) with no other key.

    The snake's keys have no value here but "absent" (None): they are required for the
    snake and refused for a standard task (:meth:`_keys_of_the_task`).

    ``time_feature`` (issue 28): whether the policies' environments append sb3-contrib's
    time feature (rl-baselines3-zoo's Swimmer setting); the reward nets never see it.
    Refused for the snake, whose episode length is set per roll-out (``rollout.steps``)
    and whose probe and pictures make it without wrappers, and for a task without a
    time limit (the feature is the remaining fraction of it).
    """

    task: StrictStr
    time_feature: bool
    episode_length: int | None = Field(None, gt=0)
    timestep: float | None = Field(None, gt=0, allow_inf_nan=False)
    frame_skip: int | None = Field(None, gt=0)
    a1: float | None = Field(None, gt=0, allow_inf_nan=False)
    a2: float | None = Field(None, gt=0, allow_inf_nan=False)
    b1: float | None = Field(None, gt=0, allow_inf_nan=False)
    r_max: float | None = Field(None, gt=0, allow_inf_nan=False)

    @field_validator("task")
    @classmethod
    def _known_task(cls, value: str) -> str:
        from snake_trex.envs.task_ids import TaskError, check_task_id

        try:
            check_task_id(value)
        except TaskError as err:
            raise ValueError(str(err)) from None
        return value

    @field_validator("time_feature")
    @classmethod
    def _time_feature_of_the_task(cls, value: bool, info: ValidationInfo) -> bool:
        task = info.data.get("task")
        if not value or task is None:  # a bad task is reported by its own key
            return value
        from snake_trex.envs.task_ids import is_snake

        if is_snake(task):
            raise ValueError(
                "the snake takes no time feature: its episode length is set per roll-out "
                "and its probe and pictures make it without wrappers"
            )
        import gymnasium as gym

        if gym.envs.registry[task].max_episode_steps is None:
            raise ValueError(f"task {task!r} has no time limit for the time feature to count down")
        return value

    @model_validator(mode="after")
    def _keys_of_the_task(self) -> EnvParams:
        given = [k for k in SNAKE_ENV_KEYS if getattr(self, k) is not None]
        if self.is_snake:
            missing = [k for k in SNAKE_ENV_KEYS if k not in given]
            if missing:
                raise ValueError(f"task 'snake' needs {', '.join(missing)}")
        elif given:
            raise ValueError(f"{', '.join(given)}: the snake's keys; task {self.task!r} takes none")
        return self

    @property
    def is_snake(self) -> bool:
        from snake_trex.envs.task_ids import is_snake

        return is_snake(self.task)

    def kwargs(self) -> dict[str, Any]:
        """``make_task_env`` keyword arguments: the task and, for the snake, its keys."""
        return self.model_dump(exclude_none=True)

    def snake_kwargs(self) -> dict[str, Any]:
        """``PlanarSnakeEnv`` keyword arguments; ValueError for a standard task."""
        if not self.is_snake:
            raise ValueError(f"env.task: {self.task!r} is not the snake")
        return {k: getattr(self, k) for k in SNAKE_ENV_KEYS}


class CurriculumParams(_Section):
    """Target-velocity curriculum (section 2.4.1 and the original environment code)."""

    warmup_episodes: int = Field(ge=0)
    warmup_velocity: float = Field(ge=0, allow_inf_nan=False)
    cycle: tuple[StrictFloat, ...] = Field(min_length=1, strict=False)

    @field_validator("cycle")
    @classmethod
    def _finite_velocities(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if not all(0 <= v < float("inf") for v in value):
            raise ValueError(f"velocities must be finite and >= 0, got {list(value)}")
        return value


class DemonstratorParams(PPOConfig):
    """Table A.1 plus the checkpointing of section 4.1."""

    seed: int = Field(ge=0, lt=2**32)
    checkpoint_every: int = Field(gt=0)
    curriculum: CurriculumParams | None = None  # the snake's only (Params checks)


class RolloutParams(_Section):
    """Section 4.1 steps 2-4: one episode per checkpoint."""

    steps: int = Field(gt=0)
    target_velocity: float | None = Field(None, ge=0, allow_inf_nan=False)  # the snake's only
    deterministic: bool
    seed: int = Field(ge=0, lt=2**32)
    workers: int = Field(ge=1)


class NoiseRolloutParams(_Section):
    """D-REX's noise roll-outs of the demonstrator's last checkpoint (beyond the thesis;
    :mod:`snake_trex.rl.noise_rollout`), at ``rollout``'s steps and target velocity."""

    levels: tuple[StrictFloat, ...] = Field(min_length=2, strict=False)
    episodes_per_level: int = Field(ge=1)
    seed: int = Field(ge=0, lt=2**32)

    @field_validator("levels")
    @classmethod
    def _noise_levels(cls, value: tuple[float, ...]) -> tuple[float, ...]:
        if not all(0.0 <= v <= 1.0 for v in value):  # NaN fails too
            raise ValueError(f"noise levels ε must be in [0, 1], got {list(value)}")
        if len(set(value)) != len(value):
            raise ValueError(f"entries must be distinct, got {list(value)}")
        return value


class DataParams(_Section):
    """Section 4.1: split and sub-trajectories."""

    n_train: int = Field(gt=0)
    n_test: int = Field(gt=0)
    n_sub: int = Field(gt=0)
    sub_len: int = Field(gt=0)


class RewardNetParams(TrainConfig):
    """Section 4.3 and table A.3: which nets to train, and how (:class:`TrainConfig`).

    ``inputs`` (issue 28) is what every net of the pipeline reads of a step, in training
    and in RL: ``observation`` (the thesis), ``observation_action`` or ``transition``;
    any other value is refused naming the key. Every kind works with every other key:
    ``masked_inputs`` names observation columns and masks them in each observation of
    the inputs (both of a transition), never the action; the relabelling rounds, the
    reward bound, the probe and D-REX's noise roll-outs read the same inputs (the
    roll-outs record the steps' actions and episode starts). What cannot work is
    refused where it shows: a trajectory file without the steps (rolled out before
    they were stored) by its missing array, a net trained on other inputs when it is
    loaded (:func:`snake_trex.preference.prefnet.load_prefnet`).
    """

    approaches: tuple[StrictStr, ...] = Field(min_length=1, strict=False)
    seeds: tuple[StrictInt, ...] = Field(strict=False)
    optimizer: Literal["adam"]
    # the training tuples: the thesis' (checkpoints), D-REX's (noise) or both
    # (snake_trex.preference.noise_ranking)
    demonstrations: Literal["checkpoints", "noise", "mixed"]
    noise_margin: float = Field(
        ge=0.0, lt=1.0, description="least |ε_a - ε_b| of a noise tuple's members (D-REX)"
    )

    @field_validator("approaches")
    @classmethod
    def _distinct_approaches(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(value)) != len(value):
            raise ValueError(f"entries must be distinct, got {list(value)}")
        return value

    @field_validator("seeds")
    @classmethod
    def _distinct_seeds(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return _check_seeds(value)

    def train_config(self) -> TrainConfig:
        """The training hyperparameters of this section, as :class:`TrainConfig`."""
        return TrainConfig(**self.model_dump(include=set(TrainConfig.model_fields)))


class PolicyParams(PPOConfig):
    """Table A.2 and section 5.2, and the choices the thesis leaves open (docs/rl.md)."""

    agents: tuple[StrictInt, ...] = Field(strict=False)
    normalize_reward: bool
    min_distance: float = Field(ge=0, allow_inf_nan=False)
    reward_ensemble: Literal["single", "mean", "lower_bound"]
    ensemble_std_weight: float = Field(ge=0, allow_inf_nan=False)
    reward_bound: Literal["none", "demonstrations"]
    ctrl_cost: float = Field(ge=0, allow_inf_nan=False)
    net_normalization: Literal["none", "running_std"]
    net_clip: float = Field(gt=0, allow_inf_nan=False)
    evaluation_seeds: tuple[StrictInt, ...] = Field(min_length=5, strict=False)
    table_protocol: Literal["mean_action", "sampled"]

    @field_validator("agents", "evaluation_seeds")
    @classmethod
    def _distinct_non_negative(cls, value: tuple[int, ...]) -> tuple[int, ...]:
        return _check_seeds(value)

    @model_validator(mode="after")
    def _bound_in_raw_units(self) -> PolicyParams:
        if self.net_normalization != "none" and self.reward_bound != "none":
            raise ValueError(
                "reward_bound: a bound in r̂'s own units cannot be combined with "
                f"net_normalization {self.net_normalization!r}"
            )
        return self


CONTROL_KINDS = ("untrained", "untrained_log_std_0", "ground_truth")
"""Controls: an untrained agent at our initial std and at PPO1's std 1.0, and one
trained on the ground-truth reward for ``policy.total_timesteps``."""


class ControlParams(_Section):
    """The control agents of docs/rl.md, trained and evaluated by the policy stages' code."""

    kinds: tuple[Literal["untrained", "untrained_log_std_0", "ground_truth"], ...] = Field(
        strict=False
    )
    seed: int = Field(ge=0, lt=2**32)

    @field_validator("kinds")
    @classmethod
    def _distinct(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(value)) != len(value):
            raise ValueError(f"entries must be distinct, got {list(value)}")
        return value


class RelabelParams(_Section):
    """Relabelling rounds by a scripted teacher during the agents' training (issue 20 (h),
    :mod:`snake_trex.rl.relabel`); ``rounds: 0`` is the thesis' offline R̂."""

    rounds: int = Field(ge=0)
    pairs_per_round: int = Field(gt=0)
    episodes_per_round: int = Field(gt=0)
    epochs: int = Field(gt=0)
    seed: int = Field(ge=0, lt=2**32)

    @property
    def label_budget(self) -> int:
        """The teacher's labels over an agent's training: ``rounds * pairs_per_round``."""
        return self.rounds * self.pairs_per_round


class EvaluationParams(_Section):
    """Sections 5.1 and 5.3."""

    random_permutations: int = Field(gt=0)
    random_seed: int = Field(ge=0, lt=2**32)


class StatisticsParams(_Section):
    """The statistics of few agents (Agarwal et al. 2021; beyond the thesis, issue 27),
    computed by :mod:`snake_trex.evaluation.intervals` for the calibration report: the
    percentile stratified bootstrap's repetitions, its confidence level, the seed of its
    resampling, and the number of thresholds τ of a performance profile."""

    bootstrap_reps: int = Field(ge=1)
    confidence: float = Field(gt=0, lt=1, allow_inf_nan=False)
    seed: int = Field(ge=0, lt=2**32)
    profile_points: int = Field(ge=2)


class SelectionParams(_Section):
    """Section 5's selection rule, measured (beyond the thesis; ``repro audit-controls``,
    :mod:`snake_trex.evaluation.selection`): the confidence level of the Wilson score
    interval of each approach's pass rate, and so of the agents one would train to print
    the thesis' count of passing agents. The snake's only (the rule and its printed
    tables are the thesis')."""

    confidence: float = Field(gt=0, lt=1, allow_inf_nan=False)


class ListwiseParams(_Section):
    """The listwise extension of the snake's ranking half (beyond the thesis; issue 27,
    item 6; docs/preference.md "The listwise extension page"): nets of ``approaches``
    trained with ``loss`` instead of ``reward_net.loss``, on the same demonstrations,
    with ``reward_net``'s seeds and every other training setting, so that net
    (approach, seed) sees the thesis' net's tuples and starts from its weights. The
    loss's fit to the approaches is checked with the registries' names
    (:func:`snake_trex.preference.approaches.check_param_names`), as ``reward_net.loss``'s;
    the section's relation to ``reward_net`` by :meth:`Params.listwise`, where it runs."""

    loss: StrictStr
    approaches: tuple[StrictStr, ...] = Field(min_length=1, strict=False)

    @field_validator("approaches")
    @classmethod
    def _distinct_approaches(cls, value: tuple[str, ...]) -> tuple[str, ...]:
        if len(set(value)) != len(value):
            raise ValueError(f"entries must be distinct, got {list(value)}")
        return value


class Params(_Section):
    env: EnvParams
    demonstrator: DemonstratorParams
    rollout: RolloutParams
    noise_rollout: NoiseRolloutParams
    data: DataParams
    reward_net: RewardNetParams
    policy: PolicyParams
    controls: ControlParams
    relabel: RelabelParams
    evaluation: EvaluationParams
    # the calibration report's (calibration/params/<task>_thesis.yaml); absent elsewhere,
    # and calibration-report refuses a file without it
    statistics: StatisticsParams | None = None
    # section 5's rule measured by the controls stage: required for the snake, refused
    # elsewhere (_snake_only_keys)
    selection: SelectionParams | None = None
    # the snake pipeline's listwise extension (params.yaml); absent elsewhere, and the
    # extension's stages (train-reward --listwise, ...) refuse a file without it
    extension_listwise: ListwiseParams | None = None

    @model_validator(mode="after")
    def _snake_only_keys(self) -> Params:
        snake = self.env.is_snake
        for key, value in (
            ("demonstrator.curriculum", self.demonstrator.curriculum),
            ("rollout.target_velocity", self.rollout.target_velocity),
            ("selection", self.selection),
        ):
            if snake and value is None:
                raise ValueError(f"{key}: required for task 'snake'")
            if not snake and value is not None:
                raise ValueError(f"{key}: the snake's key; task {self.env.task!r} has none")
        if not snake and self.reward_net.masked_inputs:
            raise ValueError(
                "reward_net.masked_inputs: names the snake's input groups; task "
                f"{self.env.task!r} has none (use [] for its net)"
            )
        return self

    @model_validator(mode="after")
    def _relabel_fits(self) -> Params:
        if self.relabel.rounds == 0:
            return self
        if self.reward_net.demonstrations != "checkpoints":
            raise ValueError(
                "relabel.rounds: the rounds go on from the thesis' tuples; reward_net."
                f"demonstrations {self.reward_net.demonstrations!r} is not supported with them"
            )
        if self.policy.reward_bound != "none":
            raise ValueError(
                "relabel.rounds: the bound policy.reward_bound 'demonstrations' is fixed "
                "before training and would not follow the relabelled R̂"
            )
        if self.relabel.rounds >= self.policy.total_timesteps // self.policy.n_steps_total:
            raise ValueError(
                f"relabel.rounds: {self.relabel.rounds} rounds need more PPO batches than "
                f"policy.total_timesteps / policy.n_steps_total gives"
            )
        return self

    @model_validator(mode="after")
    def _enough_checkpoints(self) -> Params:
        d = self.demonstrator
        n_checkpoints = d.total_timesteps // d.checkpoint_every
        needed = self.data.n_train + self.data.n_test
        if needed > n_checkpoints:
            raise ValueError(
                f"data.n_train + data.n_test = {needed} trajectories, but the demonstrator "
                f"saves only {n_checkpoints} checkpoints (demonstrator.total_timesteps / "
                "demonstrator.checkpoint_every)"
            )
        if self.data.sub_len >= self.rollout.steps:  # starts l ~ U[0, Λ - λ - 1] (4.1)
            raise ValueError(
                f"data.sub_len = {self.data.sub_len} must be shorter than a roll-out "
                f"(rollout.steps = {self.rollout.steps}): section 4.1 needs Λ >= λ + 1"
            )
        return self

    def listwise(self) -> Params:
        """These parameters with ``extension_listwise``'s loss and approaches in
        ``reward_net`` (every other key as given): what the extension's stages run on.

        ValueError naming the key if the file has no such section, if an approach of it
        is not one of ``reward_net.approaches`` (each listwise net is set beside the
        thesis-loss nets of its approach) or if its loss is ``reward_net.loss``. Checked
        here, where the extension runs, not when the file is validated: a study's
        params (the repository's params.yaml with other approaches or another loss,
        studies/) carry the section without running the extension."""
        ext = self.extension_listwise
        if ext is None:
            raise ValueError("extension_listwise: the section is missing (the listwise stages)")
        absent = [a for a in ext.approaches if a not in self.reward_net.approaches]
        if absent:
            raise ValueError(
                f"extension_listwise.approaches: {absent} not in reward_net.approaches: each "
                "listwise net is set beside the thesis-loss nets of its approach"
            )
        if ext.loss == self.reward_net.loss:
            raise ValueError(
                f"extension_listwise.loss: {ext.loss!r} is reward_net.loss; the extension "
                "would train the thesis' nets again"
            )
        net = self.reward_net.model_copy(update={"loss": ext.loss, "approaches": ext.approaches})
        return self.model_copy(update={"reward_net": net})

    @model_validator(mode="after")
    def _noise_pairs_exist(self) -> Params:
        r = self.reward_net
        levels = self.noise_rollout.levels
        if r.demonstrations != "checkpoints" and max(levels) - min(levels) < r.noise_margin - 1e-9:
            raise ValueError(
                f"reward_net.noise_margin: {r.noise_margin} is wider than the noise levels' "
                f"range {min(levels)}..{max(levels)} (noise_rollout.levels): no pair of them "
                "can be labelled"
            )
        return self


def parse_params(data: Any, source: str = "params") -> Params:
    """Validate a parsed mapping; :class:`ConfigError` names every bad key."""
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping of sections, got {type(data).__name__}")
    try:
        return Params.model_validate(data)
    except ValidationError as err:
        raise ConfigError("\n".join(validation_messages(err, source))) from None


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
    try:
        return io.read_yaml(path)
    except io.YamlError as err:
        raise ConfigError(str(err)) from None
