"""The snake environment (section 2.4): API, physics, determinism, bad input."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gym_check_env
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import snake_trex
from snake_trex.envs.curriculum import CurriculumWrapper, TargetVelocityCurriculum
from snake_trex.envs.gait import GaitController, run_gait_episode
from snake_trex.envs.model import ASSET_PATH, build_snake_xml
from snake_trex.envs.rewards import ground_truth_reward
from snake_trex.envs.snake import OBS_DIM, PlanarSnakeEnv


@pytest.fixture()
def env() -> PlanarSnakeEnv:
    return PlanarSnakeEnv()


def test_registered_and_makeable() -> None:
    env = gym.make(snake_trex.ENV_ID)
    obs, info = env.reset(seed=0)
    assert obs.shape == (OBS_DIM,)
    assert env.observation_space.shape == (27,)
    assert env.action_space.shape == (8,)
    assert np.all(env.action_space.low == -1.5) and np.all(env.action_space.high == 1.5)
    assert info["target_velocity"] == 0.1


def test_gymnasium_env_checker() -> None:
    gym_check_env(PlanarSnakeEnv(), skip_render_check=True)


def test_sb3_env_checker() -> None:
    sb3_check_env(PlanarSnakeEnv(), warn=False)


def test_committed_asset_matches_generator() -> None:
    assert ASSET_PATH.read_text() == build_snake_xml()


def test_model_figures() -> None:
    model = mujoco.MjModel.from_xml_path(str(ASSET_PATH))
    assert model.nu == 8
    assert np.allclose(model.actuator_gainprm[:, 0], 20.0)  # kp
    assert np.allclose(model.actuator_forcerange, [[-20.0, 20.0]] * 8)
    assert np.allclose(model.actuator_ctrlrange, [[-1.5, 1.5]] * 8)
    hinges = [model.joint(f"joint{i}") for i in range(1, 9)]
    assert all(np.allclose(np.degrees(j.range), [-90, 90]) for j in hinges)
    wheels = [model.geom(i) for i in range(model.ngeom) if "wheel" in model.geom(i).name]
    assert len(wheels) == 18
    floor = model.geom("floor").id
    touching = {
        i for i in range(model.ngeom) if model.geom_contype[i] & model.geom_conaffinity[floor]
    }
    assert touching - {floor} == {w.id for w in wheels}  # only wheels touch the floor
    assert model.opt.timestep * 5 == pytest.approx(0.05)


def test_episode_truncates_at_1000_steps(env: PlanarSnakeEnv) -> None:
    env.reset(seed=0)
    zero = np.zeros(8)
    for k in range(1000):
        _, _, terminated, truncated, _ = env.step(zero)
        assert not terminated
        assert truncated == (k == 999)


def test_info_and_reward_consistent(env: PlanarSnakeEnv) -> None:
    env.reset(seed=1, options={"target_velocity": 0.15})
    ctrl = GaitController()
    obs = np.zeros(27)
    for k in range(50):
        obs, reward, _, _, info = env.step(ctrl.act(obs, k * env.dt))
    for key in ("distance", "velocity", "power_normalized", "reward_velocity", "reward_power"):
        assert np.isfinite(info[key])
    assert info["target_velocity"] == 0.15 and obs[26] == np.float32(0.15)
    assert reward == pytest.approx(
        ground_truth_reward(info["velocity"], 0.15, info["power_normalized"])
    )
    assert info["velocity"] == pytest.approx(info["distance"] / env.dt)
    assert reward == pytest.approx(info["reward_velocity"] * info["reward_power"])


def test_velocimeter_matches_mujoco_sensor(env: PlanarSnakeEnv) -> None:
    env.reset(seed=0)
    ctrl = GaitController()
    obs = np.zeros(27)
    for k in range(40):
        obs, *_ = env.step(ctrl.act(obs, k * env.dt))
    mujoco.mj_forward(env.model, env.data)
    sensor = env.model.sensor("head_velocimeter")
    assert obs[17] == pytest.approx(env.data.sensordata[sensor.adr[0]], abs=1e-5)


def test_default_gait_moves_forward(env: PlanarSnakeEnv) -> None:
    result = run_gait_episode(env, GaitController(), seed=0)
    assert result.steps == 1000
    assert result.distance >= 2.0
    assert env.data.qpos[0] >= 2.0  # along +x


def test_zero_action_stays_put(env: PlanarSnakeEnv) -> None:
    env.reset(seed=0)
    total = 0.0
    for _ in range(1000):
        *_, info = env.step(np.zeros(8))
        total += info["distance"]
    assert abs(total) < 0.1 and abs(env.data.qpos[0]) < 0.1


def test_random_actions_keep_the_snake_on_the_ground(env: PlanarSnakeEnv) -> None:
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    highest = 0.0
    for _ in range(1000):
        obs, reward, *_ = env.step(rng.uniform(-1.5, 1.5, size=8))
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
        highest = max(highest, float(env.data.xpos[1:, 2].max()))
    assert highest < 0.2
    assert env.data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number == 0


def test_out_of_range_actions_are_clipped(env: PlanarSnakeEnv) -> None:
    env.reset(seed=0)
    env.step(np.full(8, 7.0))
    assert np.all(env.data.ctrl == 1.5)
    env.step(np.full(8, -7.0))
    assert np.all(env.data.ctrl == -1.5)


def _episode(seed: int, n: int = 200) -> np.ndarray:
    env = PlanarSnakeEnv()
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(123)
    out = [obs]
    for _ in range(n):
        obs, *_ = env.step(rng.uniform(-1.5, 1.5, size=8))
        out.append(obs)
    return np.array(out)


def test_seeded_episodes_are_identical() -> None:
    assert np.array_equal(_episode(7), _episode(7))
    assert not np.array_equal(_episode(7), _episode(8))


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"target_velocity": -0.1}, "target_velocity"),
        ({"target_velocity": float("nan")}, "target_velocity"),
        ({"a1": 0.0}, "a1"),
        ({"episode_length": 0}, "episode_length"),
        ({"frame_skip": 0}, "frame_skip"),
        ({"reset_noise_scale": -1.0}, "reset_noise_scale"),
    ],
)
def test_bad_constructor_arguments(kwargs: dict, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        PlanarSnakeEnv(**kwargs)


def test_bad_action_and_options(env: PlanarSnakeEnv) -> None:
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action"):
        env.step(np.zeros(7))
    with pytest.raises(ValueError, match="options"):
        env.reset(options={"speed": 0.1})
    with pytest.raises(ValueError, match="target_velocity"):
        env.reset(options={"target_velocity": -1.0})


def test_curriculum_schedule() -> None:
    c = TargetVelocityCurriculum()
    assert [c(e) for e in (0, 50, 99)] == [0.1, 0.1, 0.1]
    assert [c(100 + k) for k in range(6)] == [0.05, 0.10, 0.15, 0.20, 0.25, 0.05]
    with pytest.raises(ValueError, match="episode"):
        c(-1)


def test_curriculum_wrapper_global_episode_index() -> None:
    c = TargetVelocityCurriculum(warmup_episodes=2)
    envs = [
        CurriculumWrapper(PlanarSnakeEnv(episode_length=1), c, rank=r, n_envs=3) for r in range(3)
    ]
    seen = []
    for _ in range(3):  # three lock-step rounds of three envs = global episodes 0..8
        for e in envs:
            _, info = e.reset(seed=0)
            seen.append(info["target_velocity"])
    assert seen == [c(k) for k in range(9)]


def test_rgb_array_rendering_tracks_the_snake(tmp_path: Path) -> None:
    from snake_trex.envs.gait import GaitController
    from snake_trex.report.media import episode_frames, write_gif, write_png

    with pytest.raises(ValueError, match="render_mode"):
        PlanarSnakeEnv(render_mode="ascii")
    env = PlanarSnakeEnv(render_mode="rgb_array", render_width=160, render_height=120)
    gait = GaitController()
    frames = episode_frames(
        env, lambda obs: gait.act(obs, 0.0), steps=6, seed=0, target_velocity=0.1, every=3
    )
    assert len(frames) == 3 and frames[0].shape == (120, 160, 3) and frames[0].dtype == np.uint8
    assert frames[0].std() > 5  # a picture, not a blank frame
    assert not np.array_equal(frames[0], frames[-1])  # the snake moved
    write_gif(tmp_path / "a.gif", frames, fps=10)
    write_png(tmp_path / "a.png", frames[0])
    assert (tmp_path / "a.gif").read_bytes()[:3] == b"GIF"
    assert (tmp_path / "a.png").read_bytes()[:4] == b"\x89PNG"
    env.close()
    assert PlanarSnakeEnv().render() is None  # no render mode: nothing to draw
