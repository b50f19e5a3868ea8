"""Standard Gymnasium tasks through the chain (issue 19): the task parameter, x distance,
early termination in roll-outs, the sampler and the wrapper, T-REX's labels by return and
its per-net normalisation of r̂, and inputs of another task."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from stable_baselines3.common.running_mean_std import RunningMeanStd

from snake_trex.config import ConfigError, parse_params
from snake_trex.envs.tasks import (
    TaskError,
    XDistance,
    check_task_id,
    check_x_position,
    make_task_env,
)
from snake_trex.preference.approaches import dataset_from_pool, get_approach, return_ranks
from snake_trex.preference.prefnet import PrefNet, PrefNetFileError, load_prefnet, save_prefnet
from snake_trex.preference.subtrajectories import sample_subtrajectories
from snake_trex.preference.trajectories import Trajectory
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.checkpoints import CheckpointFileError, list_checkpoints, load_checkpoint
from snake_trex.rl.learned_reward import LearnedReward, normalize_by_running_std
from snake_trex.rl.policy import evaluate_agent, train_policy
from snake_trex.rl.ppo import make_vec_env
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.rl.rollout import RolloutSettings, rollout
from snake_trex.testing.params import paper_params, ppo_config

HOPPER = {"task": "Hopper-v5"}
TINY = ppo_config(total_timesteps=1024, n_steps_total=512, n_envs=2, n_epochs=1, batch_size=128)
CALIBRATION = Path(__file__).resolve().parents[1] / "calibration" / "params"


def _flailing_actor(obs_dim: int, act_dim: int, std: float = 1.0) -> NumpyGaussianActor:
    """Zero mean, wide noise: a Hopper falls within a few dozen steps."""
    return NumpyGaussianActor(
        obs_mean=np.zeros(obs_dim),
        obs_std=np.ones(obs_dim),
        clip_obs=np.inf,
        weights=(np.zeros((obs_dim, act_dim)),),
        biases=(np.zeros(act_dim),),
        activation="Tanh",
        std=np.full(act_dim, std),
        low=-np.ones(act_dim),
        high=np.ones(act_dim),
    )


# ------------------------------------------------------------------ the task parameter


def test_task_ids_are_checked_without_making_the_env() -> None:
    check_task_id("snake")
    check_task_id("HalfCheetah-v5")
    with pytest.raises(TaskError, match="unknown task 'Cheetah-v0'"):
        check_task_id("Cheetah-v0")
    with pytest.raises(TaskError, match="not a Gymnasium MuJoCo task"):
        check_task_id("CartPole-v1")
    with pytest.raises(TaskError, match="has no x position"):
        make_task_env("Reacher-v5")
    with pytest.raises(TaskError, match="takes no environment options"):
        make_task_env("Hopper-v5", episode_length=5)


@pytest.mark.parametrize(
    ("task", "measurable"),
    [("HalfCheetah-v5", True), ("Swimmer-v5", True), ("Reacher-v5", False),
     ("InvertedPendulum-v5", False), ("Pusher-v5", False)],
)  # fmt: skip
def test_the_x_position_read_from_the_class_is_the_made_envs(task: str, measurable: bool) -> None:
    """check_x_position (no env made) and make_task_env agree; subproc workers are not
    started for a task without an x position (their TaskError would not reach us)."""
    if measurable:
        check_x_position(task)
        make_task_env(task).close()
        return
    for make in (check_x_position, make_task_env):
        with pytest.raises(TaskError, match=f"task '{task}' has no x position"):
            make(task)
    with pytest.raises(TaskError, match="has no x position"):
        make_vec_env(2, {"task": task}, vec_env="subproc")


def test_x_distance_is_the_torso_displacement() -> None:
    env = make_task_env("HalfCheetah-v5")
    assert isinstance(env, XDistance)
    env.reset(seed=0)
    start = env.x_position()
    total = 0.0
    rng = np.random.default_rng(0)
    for _ in range(20):
        _, _, _, _, info = env.step(rng.uniform(-1, 1, 6))
        assert info["distance"] == pytest.approx(info["x_position"] - (start + total))
        total += info["distance"]
        assert "reward_power" not in info  # the snake's only: absent, not faked
    assert env.x_position() - start == pytest.approx(total)
    assert np.isnan(env.pose()[1])


def _task_params(**overrides: dict) -> dict:
    from snake_trex.config import merge_overrides, read_yaml

    return merge_overrides(read_yaml(CALIBRATION / "hopper_trex.yaml"), overrides)


def test_params_of_a_task_refuse_the_snakes_keys_and_the_snake_needs_them() -> None:
    assert parse_params(_task_params()).env.kwargs() == {"task": "Hopper-v5", "time_feature": False}
    cases = [
        ({"env": {"a1": 0.2}}, r"env: .*a1: the snake's keys; task 'Hopper-v5' takes none"),
        ({"rollout": {"target_velocity": 0.1}}, r"rollout.target_velocity: the snake's key"),
        ({"env": {"task": "Hoppr-v5"}}, r"env.task: .*unknown task 'Hoppr-v5'"),
        (
            {"reward_net": {"masked_inputs": ["heading"]}},
            r"reward_net.masked_inputs: names the snake's input groups; task 'Hopper-v5' has none",
        ),
        ({"policy": {"net_normalization": "zscore"}}, r"policy.net_normalization"),
        (
            {"policy": {"reward_bound": "demonstrations"}},
            r"reward_bound: a bound in r̂'s own units cannot be combined",
        ),
    ]
    for overrides, message in cases:
        with pytest.raises(ConfigError, match=message):
            parse_params(_task_params(**overrides), "p.yaml")
    snake = paper_params().model_dump(exclude_none=True)
    del snake["env"]["a1"]
    with pytest.raises(ConfigError, match="task 'snake' needs a1"):
        parse_params(snake)
    del snake["rollout"]["target_velocity"]
    with pytest.raises(ConfigError, match=r"rollout.target_velocity: required for task 'snake'"):
        parse_params({**snake, "env": paper_params().env.model_dump(exclude_none=True)})


def test_the_calibration_settings_share_their_demonstrations() -> None:
    """Within a task the two settings differ only in preference learning and the wrapper."""
    from snake_trex.config import read_yaml

    for task in ("halfcheetah", "hopper", "swimmer"):
        trex = read_yaml(CALIBRATION / f"{task}_trex.yaml")
        thesis = read_yaml(CALIBRATION / f"{task}_thesis.yaml")
        for section in ("env", "demonstrator", "rollout", "controls", "evaluation"):
            assert trex[section] == thesis[section], (task, section)
        assert {k for k in trex["data"] if trex["data"][k] != thesis["data"][k]} == {"sub_len"}
        changed = {k for k in trex["policy"] if trex["policy"][k] != thesis["policy"][k]}
        assert changed == {"agents", "reward_ensemble", "ctrl_cost", "net_normalization"}
        parse_params(trex)
        parse_params(thesis)


# ------------------------------------------------------------------ early termination


def test_a_rollout_resets_after_a_fall_and_keeps_lambda_steps() -> None:
    env = make_task_env("Hopper-v5")
    actor = _flailing_actor(11, 3, std=2.0)
    settings = RolloutSettings(steps=300, target_velocity=None, deterministic=False, seed=0)
    traj = rollout(actor, env, settings, timestep=0, seed=3)
    assert traj.length == 300 and traj.obs_dim == 11 and traj.power_reward is None
    assert traj.n_terminations >= 2  # several episodes within Λ steps
    # the state stored at a terminating step is the terminal one (an unhealthy Hopper)
    k = int(np.flatnonzero(traj.terminated)[0])
    height, angle = traj.states[k, 0], traj.states[k, 1]
    assert not (height > 0.7 and abs(angle) < 0.2)
    # the measures are the first episode's, the episode as the task defines it
    assert traj.episode_length == k + 1
    assert traj.cumulative_reward == pytest.approx(traj.reward[: k + 1].sum())
    assert traj.cumulative_distance == pytest.approx(traj.distance[: k + 1].sum())
    again = rollout(actor, make_task_env("Hopper-v5"), settings, timestep=0, seed=3)
    np.testing.assert_array_equal(traj.states, again.states)  # seeded resets: same bytes


def test_the_wrapper_scores_the_terminal_state_of_a_fallen_hopper() -> None:
    torch.manual_seed(0)
    net = PrefNet(obs_dim=11)
    wrapped = LearnedRewardVecEnv(make_vec_env(2, HOPPER), net)
    wrapped.seed(0)
    wrapped.reset()
    rng = np.random.default_rng(0)
    ended = 0
    learned = np.zeros(2)
    for _ in range(200):
        _obs, rewards, dones, infos = wrapped.step(rng.uniform(-1, 1, size=(2, 3)))
        learned += rewards
        for i in np.flatnonzero(dones):
            ended += 1
            terminal = infos[i]["terminal_observation"]
            with torch.no_grad():
                expected = float(net(torch.as_tensor(terminal[None], dtype=torch.float32))[0])
            assert rewards[i] == pytest.approx(expected, rel=1e-5)
            assert infos[i]["episode_learned_return"] == pytest.approx(learned[i], rel=1e-4)
            assert not infos[i]["TimeLimit.truncated"]  # it fell, the time limit is 1000
            learned[i] = 0.0
    assert ended >= 2


# ------------------------------------------------------------------ T-REX's pieces


def _trajectories(returns: list[float], length: int = 30) -> list[Trajectory]:
    rng = np.random.default_rng(0)
    return [
        Trajectory(
            rng.standard_normal((length, 4)),
            np.zeros(length),
            np.full(length, r / length),
            None,
            1000 * i,
        )
        for i, r in enumerate(returns)
    ]


def test_trex_pairs_prefer_the_trajectory_with_the_higher_return() -> None:
    returns = [5.0, -3.0, 12.0, 0.5, 7.0]  # not in checkpoint order: the labels must not care
    trajs = _trajectories(returns)
    pool = sample_subtrajectories(trajs, n_sub=20, sub_len=10, rng=np.random.default_rng(1))
    assert return_ranks(pool)[::20].tolist() == [2, 0, 4, 1, 3]
    data = dataset_from_pool(pool, "trex_pair", np.random.default_rng(2), n_tuples=500)
    source = pool.trajectory_index[data.members]
    assert np.all(source[:, 0] != source[:, 1])  # two different trajectories
    member_returns = np.asarray(returns)[source]
    winner = data.labels.argmax(axis=1)
    assert np.all(data.labels.sum(axis=1) == 1)  # one-hot: Bradley-Terry's labels
    assert np.all(member_returns[np.arange(500), winner] == member_returns.max(axis=1))
    assert get_approach("trex_pair").ranks_by == "return"


@given(
    st.lists(
        arrays(np.float64, st.integers(1, 12), elements=st.floats(-1e3, 1e3)),
        min_size=1,
        max_size=6,
    )
)
def test_the_running_variance_is_the_variance_of_everything_seen(batches: list[np.ndarray]) -> None:
    rms = RunningMeanStd(shape=())
    for batch in batches:
        rms.update(batch)
    seen = np.concatenate(batches)
    # everything seen pooled with the initial pseudo-sample (count c = 1e-4, mean 0, var 1)
    c, n = 1e-4, seen.size
    mean = n * seen.mean() / (n + c)
    var = (c * 1.0 + n * seen.var() + c * n / (n + c) * seen.mean() ** 2) / (n + c)
    assert rms.mean == pytest.approx(mean, rel=1e-9, abs=1e-9)
    assert rms.var == pytest.approx(var, rel=1e-6, abs=1e-9)


def _stats(k: int) -> list[RunningMeanStd]:
    """One running variance per net, as LearnedReward keeps them."""
    return [RunningMeanStd(shape=()) for _ in range(k)]


def test_per_net_normalisation_divides_each_net_by_its_own_std_and_clips() -> None:
    stats = _stats(2)
    outputs = np.array([[1.0, -1.0, 1.0, -1.0], [100.0, -100.0, 100.0, 5000.0]])
    normalized = normalize_by_running_std(outputs, stats, clip=10.0)
    np.testing.assert_allclose(normalized[0], outputs[0] / np.sqrt(stats[0].var + 1e-8))
    assert np.abs(normalized).max() <= 10.0
    # a net's scale does not matter: scaled outputs give the same normalised reward
    again = normalize_by_running_std(outputs * [[3.0], [0.01]], _stats(2), clip=10.0)
    np.testing.assert_allclose(again, normalized, rtol=1e-3)


def test_learned_reward_with_trex_normalisation() -> None:
    torch.manual_seed(0)
    nets = (PrefNet(obs_dim=5), PrefNet(obs_dim=5))
    with torch.no_grad():
        nets[1].layers[4].weight.mul_(1000.0)  # a net on a far larger scale
    reward = LearnedReward(
        nets, ensemble="mean", ctrl_cost=0.1, net_normalization="running_std", net_clip=10.0
    )
    states = np.random.default_rng(0).standard_normal((64, 5))
    actions = np.full((64, 3), 0.5)
    r = reward(states, actions)
    raw = reward.net_outputs(states)
    stats = _stats(2)
    expected = normalize_by_running_std(raw, stats, 10.0).mean(axis=0) - 0.1 * 0.75
    np.testing.assert_allclose(r, expected, rtol=1e-5, atol=1e-6)
    # the big net does not dominate: after normalisation both have the same scale
    normalized = normalize_by_running_std(raw, _stats(2), 10.0)
    assert normalized.std(axis=1) == pytest.approx([1.0, 1.0], rel=0.05)
    assert reward.describe()["net_normalization"] == "running_std"
    with pytest.raises(ValueError, match="bound"):
        LearnedReward(nets, ensemble="mean", net_normalization="running_std", bound=(0.0, 1.0))


# ------------------------------------------------------------------ inputs of another task


def test_checkpoints_and_nets_of_another_task_are_refused(tmp_path: Path) -> None:
    ckpt = train_policy(None, TINY, 0, tmp_path / "agent", None, True, {"task": "HalfCheetah-v5"})
    assert list_checkpoints(tmp_path / "agent")[0] == ckpt
    load_checkpoint(ckpt, env_kwargs={"task": "HalfCheetah-v5"})
    with pytest.raises(CheckpointFileError, match=r"observations of shape \(17,\).*Hopper-v5"):
        load_checkpoint(ckpt, env_kwargs=HOPPER)
    results = evaluate_agent(
        ckpt, RolloutSettings(50, None, True, 0), [0, 1, 2, 3, 4], {"task": "HalfCheetah-v5"}
    )
    episode = results["mean_action"][0]
    assert episode.power_reward is None and episode.dy is None and episode.dx == episode.distance
    save_prefnet(tmp_path / "net.pt", PrefNet(obs_dim=17))
    assert load_prefnet(tmp_path / "net.pt").obs_dim == 17
    with pytest.raises(PrefNetFileError, match="size 17, but the task's observations have size 11"):
        load_prefnet(tmp_path / "net.pt", obs_dim=11)
