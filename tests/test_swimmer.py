"""Swimmer-v5 in the calibration pipeline (issue 28, item 1): its params files (the zoo's
PPO, the time feature), the refusals of bad input, sb3-contrib's time feature in the
policies' environments, and the reward nets that never see it."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import load_params, merge_overrides, parse_params, read_yaml
from snake_trex.envs.tasks import (
    TaskError,
    has_time_feature,
    make_task_env,
    task_observation,
    task_shapes,
)
from snake_trex.preference.prefnet import PrefNet, predict_state_rewards
from snake_trex.preference.reward_inputs import InputLayout, trajectory_inputs
from snake_trex.preference.train_config import REWARD_INPUTS
from snake_trex.rl.checkpoints import CheckpointFileError, load_checkpoint
from snake_trex.rl.policy import evaluate_agent, train_policy
from snake_trex.rl.ppo import make_vec_env
from snake_trex.rl.ppo_config import PPOConfig
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.rl.rollout import RolloutSettings, rollout, rollout_checkpoints

runner = CliRunner()
CALIBRATION = ROOT / "calibration" / "params"
SWIMMER = {"task": "Swimmer-v5", "time_feature": True}
LIMIT = 1000  # Swimmer-v5's time limit: the time feature's T
PPO_KEYS = set(PPOConfig.model_fields)


def _swimmer(setting: str = "trex") -> dict:
    return read_yaml(CALIBRATION / f"swimmer_{setting}.yaml")


# ------------------------------------------------------------------ the params files


def test_the_swimmer_files_hold_the_zoos_ppo_with_the_time_feature() -> None:
    """Both settings: Swimmer-v5 with the time feature, the same zoo PPO for the
    demonstrator and the agents (so for the controls), every other task without it."""
    for setting in ("trex", "thesis"):
        p = load_params(CALIBRATION / f"swimmer_{setting}.yaml")
        assert p.env.task == "Swimmer-v5" and p.env.time_feature
        assert p.env.kwargs() == SWIMMER
        demo = p.demonstrator.model_dump(include=PPO_KEYS - {"total_timesteps"})
        assert demo == p.policy.model_dump(include=PPO_KEYS - {"total_timesteps"})
        assert (p.policy.gamma, p.policy.n_envs, p.policy.schedule) == (0.9999, 1, "constant")
        assert p.policy.total_timesteps == 1_000_000  # the zoo's n_timesteps 1e6
        # the demonstrator stops early: its training checkpoints end at 75 k steps
        d = p.demonstrator
        assert p.data.n_train * d.checkpoint_every == 75_000
        assert (p.data.n_train + p.data.n_test) * d.checkpoint_every == d.total_timesteps
    for path in sorted(CALIBRATION.glob("*_*.yaml")):
        if not path.name.startswith("swimmer_"):
            assert load_params(path).env.time_feature is False, path.name
    assert load_params(ROOT / "params.yaml").env.time_feature is False


def _write(tmp_path: Path, data: dict) -> Path:
    path = tmp_path / "swimmer.yaml"
    path.write_text(yaml.safe_dump(data, allow_unicode=True))
    return path


def _one_error_line(tmp_path: Path, data: dict, command: list[str] | None = None) -> str:
    path = _write(tmp_path, data)
    result = runner.invoke(app, [*(command or ["params", "--base"]), str(path)])
    cli_one_line_exit_2(result)
    return result.output.strip()


SNAKE_CURRICULUM = read_yaml(ROOT / "params.yaml")["demonstrator"]["curriculum"]


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        # the snake's keys in a Swimmer file
        ({"env": {"a1": 0.2}}, r"env: .*a1: the snake's keys; task 'Swimmer-v5' takes none"),
        ({"env": {"episode_length": 1000, "frame_skip": 5}}, r"episode_length, frame_skip"),
        (
            {"demonstrator": {"curriculum": SNAKE_CURRICULUM}},
            r"demonstrator.curriculum: the snake's key; task 'Swimmer-v5' has none",
        ),
        ({"rollout": {"target_velocity": 0.1}}, r"rollout.target_velocity: the snake's key"),
        (
            {"reward_net": {"masked_inputs": ["heading"]}},
            r"reward_net.masked_inputs: names the snake's input groups; task 'Swimmer-v5'",
        ),
        # the tuned hyperparameters out of range
        ({"policy": {"gamma": 1.0001}}, r"policy.gamma: Input should be less than or equal to 1"),
        ({"demonstrator": {"gamma": 0.0}}, r"demonstrator.gamma: Input should be greater than 0"),
        ({"policy": {"gae_lambda": 1.5}}, r"policy.gae_lambda: Input should be less than"),
        ({"policy": {"learning_rate": 0.0}}, r"policy.learning_rate: Input should be greater"),
        ({"demonstrator": {"clip_obs": -10.0}}, r"demonstrator.clip_obs: Input should be greater"),
        ({"policy": {"n_envs": 3}}, r"policy: .*n_envs: must be one of"),
        ({"policy": {"batch_size": 100}}, r"policy: .*batch_size: 100 does not divide"),
        ({"policy": {"schedule": "lin"}}, r"policy.schedule: Input should be 'linear' or"),
        # the time feature itself
        ({"env": {"time_feature": "yes"}}, r"env.time_feature: Input should be a valid boolean"),
        ({"env": {"time_features": True}}, r"env.time_features: unknown key"),
    ],
)
def test_bad_swimmer_params_end_in_one_line_naming_the_key(
    tmp_path: Path, overrides: dict, message: str
) -> None:
    line = _one_error_line(tmp_path, merge_overrides(_swimmer(), overrides))
    assert line.startswith(f"error: {tmp_path / 'swimmer.yaml'}: ")
    assert re.search(message, line), line


def test_the_time_feature_is_required_and_refused_for_the_snake(tmp_path: Path) -> None:
    data = _swimmer("thesis")
    del data["env"]["time_feature"]
    assert "env.time_feature: Field required" in _one_error_line(tmp_path, data)
    snake = merge_overrides(read_yaml(ROOT / "params.yaml"), {"env": {"time_feature": True}})
    line = _one_error_line(tmp_path, snake)
    assert "env.time_feature: Value error, the snake takes no time feature" in line
    with pytest.raises(TaskError, match="takes no time feature"):
        make_task_env("snake", time_feature=True)


def test_a_stage_with_bad_swimmer_params_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "checkpoints"
    data = merge_overrides(_swimmer(), {"demonstrator": {"gamma": 1.5}})
    line = _one_error_line(tmp_path, data, ["demonstrate", "--out", str(out), "--params"])
    assert "demonstrator.gamma" in line
    assert list(tmp_path.iterdir()) == [tmp_path / "swimmer.yaml"]


# ------------------------------------------------------------------ the time feature


def test_the_time_feature_counts_the_episode_down_beside_the_tasks_observation() -> None:
    """sb3-contrib's wrapper: the task's observation, then 1 - t / T; 1 again after the
    time limit's reset. The task's observation is the plain env's, step for step."""
    timed, plain = make_task_env(**SWIMMER), make_task_env("Swimmer-v5")
    assert has_time_feature(timed) and not has_time_feature(plain)
    assert timed.observation_space.shape == (9,) and plain.observation_space.shape == (8,)
    assert task_shapes(**SWIMMER) == ((8,), (2,))  # what the nets read
    obs, _ = timed.reset(seed=4)
    ref, _ = plain.reset(seed=4)
    assert obs[-1] == 1.0
    np.testing.assert_array_equal(task_observation(obs, True), ref)
    rng = np.random.default_rng(0)
    for t in range(1, LIMIT + 1):
        action = rng.uniform(-1, 1, 2)
        obs, r, _, truncated, info = timed.step(action)
        ref, r_ref, _, truncated_ref, info_ref = plain.step(action)
        assert obs[-1] == pytest.approx(1 - t / LIMIT)
        np.testing.assert_array_equal(task_observation(obs, True), ref)
        assert (r, truncated, info["distance"]) == (r_ref, truncated_ref, info_ref["distance"])
    assert truncated and obs[-1] == pytest.approx(0.0)
    obs, _ = timed.reset()
    assert obs[-1] == 1.0
    np.testing.assert_array_equal(task_observation(obs[None], True), obs[None, :8])  # batches


class _Recorder:
    """An actor that plays fixed actions and keeps the observations it was given."""

    def __init__(self, actions: np.ndarray) -> None:
        self.actions, self.seen = actions, []

    def act(self, observation: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
        self.seen.append(np.array(observation))
        return self.actions[len(self.seen) - 1]


STEPS = LIMIT + 10  # across the time limit's reset


def _actions() -> np.ndarray:
    return np.random.default_rng(1).uniform(-1, 1, size=(STEPS, 2)).astype(np.float32)


def _rollout(env_kwargs: dict) -> tuple[_Recorder, object]:
    actor = _Recorder(_actions())
    settings = RolloutSettings(STEPS, target_velocity=None, deterministic=True)
    return actor, rollout(actor, make_task_env(**env_kwargs), settings, 0, seed=3)


def test_a_rollout_acts_on_the_time_feature_and_records_the_tasks_observation() -> None:
    actor, traj = _rollout(SWIMMER)
    _, plain = _rollout({"task": "Swimmer-v5"})
    assert traj.states.shape == (STEPS, 8) and traj.start_states.shape == (2, 8)
    for member in ("states", "start_states", "reward", "distance", "episode_start"):
        np.testing.assert_array_equal(getattr(traj, member), getattr(plain, member))
    seen = np.stack(actor.seen)
    assert seen.shape == (STEPS, 9)
    k = np.arange(STEPS)
    np.testing.assert_allclose(
        seen[:, -1], np.where(k < LIMIT, 1 - k / LIMIT, 1 - (k - LIMIT) / LIMIT)
    )
    np.testing.assert_array_equal(seen[1:LIMIT, :8].astype(np.float32), traj.states[: LIMIT - 1])


@pytest.mark.parametrize("inputs", REWARD_INPUTS)
def test_the_learned_reward_scores_the_observation_without_the_time_feature(inputs: str) -> None:
    """Every step's r̂ in the agents' environments (with the time feature, across the
    time limit's reset) is the net's r̂ of the same steps as training reads them from a
    roll-out: the task's 8 observations; a net of the 9 the policy sees is refused."""
    torch.manual_seed(0)
    net = PrefNet.for_layout(InputLayout.of(inputs, 8, 2), hidden_dim=16)
    actions = _actions()
    venv = LearnedRewardVecEnv(make_vec_env(1, SWIMMER), net)
    assert venv.time_feature and venv.observation_space.shape == (9,)  # the policy's
    venv.seed(3)
    venv.reset()
    got, dones = [], []
    for k in range(STEPS):
        _, rewards, done, _ = venv.step(actions[k][None])
        got.append(rewards[0])
        dones.append(done[0])
    assert np.flatnonzero(dones).tolist() == [LIMIT - 1]
    _, traj = _rollout(SWIMMER)
    expected = predict_state_rewards(net, trajectory_inputs(traj, net.layout))
    np.testing.assert_allclose(got, expected, rtol=1e-5, atol=1e-6)
    wide = PrefNet.for_layout(InputLayout.of(inputs, 9, 2), hidden_dim=16)
    with pytest.raises(ValueError, match=r"shape \(8,\) \(the time feature dropped\)"):
        LearnedRewardVecEnv(make_vec_env(1, SWIMMER), wide)


def test_a_policy_with_the_time_feature_is_evaluated_and_rolled_out_with_it(
    tmp_path: Path,
) -> None:
    """A checkpoint trained with the feature loads, acts and is rolled out only in
    environments with it; one trained without it is refused there (and vice versa)."""
    p = parse_params(_swimmer())
    config = PPOConfig.from_section(p.policy)
    timed = train_policy(
        None, config, 0, tmp_path / "timed", None, True, SWIMMER, total_timesteps=0
    )
    plain_kwargs = {"task": "Swimmer-v5", "time_feature": False}
    plain = train_policy(
        None, config, 0, tmp_path / "plain", None, True, plain_kwargs, total_timesteps=0
    )
    settings = RolloutSettings(30, target_velocity=None, deterministic=False, seed=0)
    (traj,) = rollout_checkpoints([timed], settings, SWIMMER)
    assert traj.states.shape == (30, 8)
    results = evaluate_agent(timed, settings, [0], SWIMMER)
    assert [len(v) for v in results.values()] == [1, 1]
    for ckpt, kwargs in ((plain, SWIMMER), (timed, plain_kwargs)):
        with pytest.raises(CheckpointFileError, match=r"observations of shape .*env.time_feature"):
            load_checkpoint(ckpt, env_kwargs=kwargs)


# ------------------------------------------------------------------ the pipeline


def test_the_calibration_pipeline_runs_swimmer_as_the_other_tasks() -> None:
    """calibration/dvc.yaml (its generator's --check: tests/test_dvc_deps.py) has every
    stage of Swimmer, on its own params files, its PPO stages tracking env (the time
    feature) and the results page its section."""
    stages = yaml.safe_load((ROOT / "calibration" / "dvc.yaml").read_text())["stages"]
    hopper = {name.removesuffix("_hopper") for name in stages if name.endswith("_hopper")}
    swimmer = {name.removesuffix("_swimmer") for name in stages if name.endswith("_swimmer")}
    recipe = {n for n in hopper if any(n.endswith(f"_{r}") for r in ("trex_triplet",
              "trex_timestep_pair", "trex_timestep_triplet"))}  # fmt: skip
    assert recipe and swimmer == hopper - recipe  # issue 27's settings: HalfCheetah, Hopper
    assert "params/swimmer_thesis.yaml" in stages["demonstrate_swimmer"]["cmd"]
    assert stages["policy_trex_swimmer"]["matrix"]["agent"] == [0, 1, 2, 3, 4]
    assert "params/swimmer_trex.yaml" in stages["policy_trex_swimmer"]["cmd"]
    for name in ("demonstrate", "control", "policy_trex", "policy_thesis", "evaluate_trex"):
        (tracked,) = stages[f"{name}_swimmer"]["params"][0].values()
        assert "env" in tracked, name
    assert "results/swimmer/section.md" in stages["results"]["deps"]
    assert stages["results"]["cmd"].endswith(
        "--section results/swimmer/section.md --out results/results.md"
    )
