"""RL stages with tiny budgets: checkpoints, roll-outs, reward wrapper, determinism."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from snake_trex.envs.curriculum import TargetVelocityCurriculum
from snake_trex.preference.prefnet import PrefNet
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.checkpoints import list_checkpoints, load_checkpoint
from snake_trex.rl.curves import CURVE_COLUMNS, read_curve
from snake_trex.rl.demonstrator import train_demonstrator
from snake_trex.rl.noise_rollout import (
    EpsilonGreedyActor,
    NoiseSchedule,
    last_checkpoint,
    noise_rollout,
    rollout_noise,
)
from snake_trex.rl.policy import (
    PROTOCOLS,
    evaluate_agent,
    make_learned_reward_env,
    protocol_summary,
    train_policy,
)
from snake_trex.rl.ppo import make_ppo, make_vec_env
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.rl.rollout import RolloutSettings, rollout, rollout_checkpoints
from snake_trex.testing.params import ppo_config

SHORT = {"episode_length": 100}
TINY = ppo_config(total_timesteps=2048, n_steps_total=512, n_envs=4, n_epochs=2, batch_size=128)


@pytest.fixture(scope="module")
def demonstrator(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("demo") / "checkpoints"
    config = TINY.model_copy(update={"total_timesteps": 4000})
    train_demonstrator(
        out,
        config,
        seed=0,
        checkpoint_every=1000,
        curriculum=TargetVelocityCurriculum(warmup_episodes=2),
        env_kwargs=SHORT,
    )
    return out


def test_checkpoints_at_expected_timesteps(demonstrator: Path) -> None:
    ckpts = list_checkpoints(demonstrator)
    assert [c.timestep for c in ckpts] == [1000, 2000, 3000, 4000]
    assert not demonstrator.with_name("checkpoints.partial").exists()
    # the demonstrator's learning curve lies beside its checkpoints, under the curriculum
    curve = read_curve(demonstrator / "curve.tsv")
    assert curve["timestep"].size == 4000 // 100 and np.isnan(curve["learned_return"]).all()
    assert set(np.round(curve["target_velocity"], 2)) <= {0.05, 0.1, 0.15, 0.2, 0.25}
    for ckpt in ckpts:
        model, vec_normalize = load_checkpoint(ckpt)
        assert vec_normalize.obs_rms.count > 1  # statistics travelled with the checkpoint
        obs = np.zeros((1, 27), dtype=np.float32)
        action, _ = model.predict(vec_normalize.normalize_obs(obs), deterministic=True)
        assert action.shape == (1, 8)


def test_checkpoints_differ_as_training_proceeds(demonstrator: Path) -> None:
    first, *_, last = list_checkpoints(demonstrator)
    a = load_checkpoint(first)[0].policy.state_dict()
    b = load_checkpoint(last)[0].policy.state_dict()
    assert any(not torch.equal(a[k], b[k]) for k in a)


def test_numpy_actor_matches_sb3_predict(demonstrator: Path) -> None:
    model, vec_normalize = load_checkpoint(list_checkpoints(demonstrator)[-1])
    actor = NumpyGaussianActor.from_sb3(model, vec_normalize)
    obs = np.random.default_rng(0).normal(scale=3.0, size=(20, 27)).astype(np.float32)
    expected, _ = model.predict(vec_normalize.normalize_obs(obs), deterministic=True)
    got = np.array([actor.act(o.astype(np.float64), None) for o in obs])
    np.testing.assert_allclose(got, expected, atol=1e-5)


def test_rollouts_shapes_and_values(demonstrator: Path) -> None:
    ckpts = list_checkpoints(demonstrator)
    settings = RolloutSettings(steps=120, target_velocity=0.15, seed=3)
    trajs = rollout_checkpoints(ckpts, settings, SHORT)
    assert [t.timestep for t in trajs] == [c.timestep for c in ckpts]
    for t in trajs:
        assert t.states.shape == (120, 27) and t.distance.shape == (120,)
        assert np.all(np.isfinite(t.states)) and np.all(np.isfinite(t.reward))
        assert np.all(t.states[:, 26] == np.float32(0.15))
        assert np.all((t.power_reward >= 0) & (t.power_reward <= 1))
    again = rollout_checkpoints(ckpts[:1], settings, SHORT)[0]
    np.testing.assert_array_equal(again.states, trajs[0].states)  # seeded
    deterministic = RolloutSettings(steps=120, target_velocity=0.15, deterministic=True)
    a = rollout_checkpoints(ckpts[:1], deterministic, SHORT)[0]
    assert not np.array_equal(a.states, trajs[0].states)


def test_rollout_workers_give_the_same_bytes(demonstrator: Path) -> None:
    """Checkpoints shared out to two processes: the same trajectories, in checkpoint order."""
    ckpts = list_checkpoints(demonstrator)[:5]
    settings = RolloutSettings(steps=60, target_velocity=0.1, seed=1)
    serial = rollout_checkpoints(ckpts, settings, SHORT)
    shared = rollout_checkpoints(ckpts, settings, SHORT, workers=2)
    for a, b in zip(serial, shared, strict=True):
        assert a.timestep == b.timestep
        for field in ("states", "distance", "reward", "power_reward"):
            assert getattr(a, field).tobytes() == getattr(b, field).tobytes()
    with pytest.raises(ValueError, match="workers"):
        rollout_checkpoints(ckpts, settings, SHORT, workers=0)


# ------------------------------------------------------------------ D-REX's noise roll-outs


class _ConstantActor:
    """A policy that always acts 5.0, outside the snake's action space, so it shows."""

    def act(self, observation: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
        return np.full(8, 5.0)


def test_epsilon_greedy_replaces_a_fraction_epsilon_of_the_actions() -> None:
    low, high = -np.ones(8), np.full(8, 2.0)
    for eps in (0.0, 0.3, 1.0):
        noisy = EpsilonGreedyActor(_ConstantActor(), eps, low, high, np.random.default_rng(0))  # type: ignore[arg-type]
        actions = np.array([noisy.act(np.zeros(27), None) for _ in range(4000)])
        policy = np.all(actions == 5.0, axis=1)
        assert abs((~policy).mean() - eps) < 0.03
        random = actions[~policy]
        assert np.all((random >= low) & (random <= high))
        if eps == 1.0:  # uniform over the space: its mean and spread
            assert np.allclose(random.mean(axis=0), 0.5, atol=0.05)
            assert np.allclose(random.std(axis=0), 3 / np.sqrt(12), atol=0.05)
    with pytest.raises(ValueError, match="noise must be in"):
        EpsilonGreedyActor(_ConstantActor(), 1.5, low, high, np.random.default_rng(0))  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="bounded action space"):
        EpsilonGreedyActor(_ConstantActor(), 0.5, low, np.full(8, np.inf), np.random.default_rng(0))  # type: ignore[arg-type]


def test_noise_schedule_orders_the_runs_level_by_level() -> None:
    schedule = NoiseSchedule((0.5, 0.0, 1.0), 2)
    assert schedule.runs() == [(0, 0.5), (1, 0.5), (2, 0.0), (3, 0.0), (4, 1.0), (5, 1.0)]
    for levels, k, message in (
        ((), 1, "at least one"),
        ((0.1, 0.1), 1, "distinct"),
        ((0.1, 1.1), 1, "noise must be in"),
        ((0.1,), 0, "episodes_per_level"),
    ):
        with pytest.raises(ValueError, match=message):
            NoiseSchedule(levels, k)


@pytest.mark.parametrize("deterministic", [False, True])
def test_zero_noise_is_the_plain_rollout_and_full_noise_ignores_the_policy(
    demonstrator: Path, deterministic: bool
) -> None:
    from snake_trex.envs.tasks import make_task_env

    first, *_, last = list_checkpoints(demonstrator)
    actors = [NumpyGaussianActor.from_sb3(*load_checkpoint(c)) for c in (first, last)]
    env = make_task_env(**SHORT)
    settings = RolloutSettings(steps=50, target_velocity=0.1, deterministic=deterministic, seed=4)
    plain = rollout(actors[1], env, settings, timestep=0, seed=4 + 3)
    quiet = noise_rollout(actors[1], env, settings, 0.0, index=3)
    assert quiet.timestep == 3 and quiet.noise == 0.0
    assert quiet.states.tobytes() == plain.states.tobytes()
    assert quiet.reward.tobytes() == plain.reward.tobytes()
    # ε = 1: every action is random, the same whichever policy is noised
    loud = [noise_rollout(a, env, settings, 1.0, index=3) for a in actors]
    assert loud[0].states.tobytes() == loud[1].states.tobytes()
    assert not np.array_equal(loud[1].states, plain.states)
    half = noise_rollout(actors[1], env, settings, 0.5, index=3)
    assert not np.array_equal(half.states, plain.states)
    assert not np.array_equal(half.states, loud[1].states)


def test_noise_rollouts_of_the_last_checkpoint_are_the_same_bytes_for_any_workers(
    demonstrator: Path,
) -> None:
    ckpts = list_checkpoints(demonstrator)
    ckpt = last_checkpoint(ckpts[::-1])
    assert ckpt.timestep == 4000  # the latest, whatever the order
    schedule = NoiseSchedule((0.0, 0.5, 1.0), 2)
    settings = RolloutSettings(steps=40, target_velocity=0.1, seed=2)
    serial = rollout_noise(ckpt, schedule, settings, SHORT)
    shared = rollout_noise(ckpt, schedule, settings, SHORT, workers=2)
    assert [t.timestep for t in serial] == [0, 1, 2, 3, 4, 5]
    assert [t.noise for t in serial] == [0.0, 0.0, 0.5, 0.5, 1.0, 1.0]
    for a, b in zip(serial, shared, strict=True):
        assert (a.timestep, a.noise) == (b.timestep, b.noise)
        for field in ("states", "distance", "reward", "power_reward"):
            assert getattr(a, field).tobytes() == getattr(b, field).tobytes()
    # the episodes of one level differ (their own seeds)
    assert not np.array_equal(serial[0].states, serial[1].states)
    assert np.all(serial[0].states[:, 26] == np.float32(0.1))  # the target velocity


def test_wrapper_reward_is_prefnet_output() -> None:
    torch.manual_seed(0)
    net = PrefNet()
    venv = make_vec_env(3, {"episode_length": 5})
    wrapped = LearnedRewardVecEnv(venv, net)
    wrapped.seed(0)
    wrapped.reset()
    rng = np.random.default_rng(0)
    crossed = False
    for _ in range(7):  # crosses an episode boundary
        obs, rewards, dones, infos = wrapped.step(rng.uniform(-1.5, 1.5, size=(3, 8)))
        states = np.array(
            [
                info["terminal_observation"] if d else o
                for o, d, info in zip(obs, dones, infos, strict=True)
            ]
        )
        with torch.no_grad():
            expected = net(torch.as_tensor(states, dtype=torch.float32)).numpy()
        np.testing.assert_allclose(rewards, expected, rtol=1e-6)
        for info in infos:
            assert "ground_truth_reward" in info and 0.0 <= info["ground_truth_reward"] <= 1.0
            assert "distance" in info and "reward_power" in info
        crossed |= bool(dones.any())
    assert crossed


def test_wrapper_uses_one_forward_pass_per_step() -> None:
    calls = []
    net = PrefNet()
    net.register_forward_hook(lambda module, inp, out: calls.append(inp[0].shape))
    wrapped = LearnedRewardVecEnv(make_vec_env(4, {"episode_length": 5}), net)
    wrapped.reset()
    for _ in range(3):
        wrapped.step(np.zeros((4, 8)))
    assert calls == [torch.Size([4, 27])] * 3


def _short_ppo_params(seed: int) -> dict[str, torch.Tensor]:
    env = make_vec_env(TINY.n_envs, SHORT)
    from stable_baselines3.common.vec_env import VecNormalize

    model = make_ppo(VecNormalize(env, norm_reward=False), TINY, seed)
    model.learn(total_timesteps=TINY.total_timesteps)
    return model.policy.state_dict()


def test_ppo_is_deterministic_for_a_seed() -> None:
    a, b = _short_ppo_params(5), _short_ppo_params(5)
    assert all(torch.equal(a[k], b[k]) for k in a)
    c = _short_ppo_params(6)
    assert any(not torch.equal(a[k], c[k]) for k in a)


def test_train_and_evaluate_policy_on_learned_reward(tmp_path: Path) -> None:
    torch.manual_seed(1)
    net = PrefNet()
    curve_path = tmp_path / "curve.tsv"
    ckpt = train_policy(
        net,
        TINY,
        seed=0,
        out_dir=tmp_path / "agent",
        target_velocity=0.1,
        env_kwargs=SHORT,
        curve_path=curve_path,
    )
    assert list_checkpoints(tmp_path / "agent") == [ckpt]
    # The learning curve: one row per finished training episode (2048 steps / 100 = 20).
    curve = read_curve(curve_path)
    assert set(curve) == set(CURVE_COLUMNS) and curve["timestep"].size == 20
    assert np.isfinite(curve["learned_return"]).all()
    assert np.allclose(curve["action_std"], np.exp(TINY.log_std_init), rtol=0.2)
    assert (curve["power_reward"] <= 100).all() and (curve["power_reward"] > 0).all()

    settings = RolloutSettings(steps=100, seed=0)
    episodes = evaluate_agent(ckpt, settings, [0, 1], SHORT)
    assert set(episodes) == set(PROTOCOLS)
    again = evaluate_agent(ckpt, settings, [0, 1], SHORT)
    assert episodes == again  # both protocols are seeded
    mean, sampled = episodes["mean_action"], episodes["sampled"]
    assert [e.seed for e in mean] == [0, 1]
    assert mean != sampled
    for e in mean + sampled:
        # Power reward per step is in (0, 1]; the true return cannot exceed it (r = r_v r_p).
        assert 0 < e.power_reward <= 100 and 0 <= e.ground_truth_return <= e.power_reward
        # The distance approaches a target straight ahead along +x: close to dx.
        assert abs(e.dx - e.distance) < 0.15
    summary = protocol_summary(mean, min_distance=1.0)
    assert summary["distance_mean"] == pytest.approx(np.mean([e.distance for e in mean]))
    assert summary["n_moved_min_distance"] == sum(e.distance >= 1.0 for e in mean)


def test_ground_truth_and_untrained_controls(tmp_path: Path) -> None:
    untrained = train_policy(
        None, TINY, 0, tmp_path / "u", 0.1, env_kwargs=SHORT, total_timesteps=0
    )
    assert untrained.timestep == 0
    model, _ = load_checkpoint(untrained)
    assert torch.allclose(model.policy.log_std, torch.full((8,), TINY.log_std_init))
    curve_path = tmp_path / "gt.tsv"
    trained = train_policy(
        None, TINY, 0, tmp_path / "g", 0.1, env_kwargs=SHORT, curve_path=curve_path
    )
    assert trained.timestep == TINY.total_timesteps
    curve = read_curve(curve_path)
    assert np.isnan(curve["learned_return"]).all()  # no learned reward on the true reward
    assert (curve["ground_truth_return"] >= 0).all()


def test_learned_reward_env_is_normalised() -> None:
    env = make_learned_reward_env(PrefNet(), TINY, target_velocity=0.2, env_kwargs=SHORT)
    obs = env.reset()
    assert obs.shape == (4, 27)
    assert env.norm_reward and env.clip_reward == 10.0
    assert np.allclose(env.get_original_obs()[:, 26], 0.2)


def test_config_rejects_bad_batches() -> None:
    with pytest.raises(ValueError, match="n_envs"):
        ppo_config(n_envs=3)
    with pytest.raises(ValueError, match="batch_size"):
        ppo_config(batch_size=100)
