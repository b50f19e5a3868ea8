"""LeanDummyVecEnv (snake_trex.rl.vec_env): SB3's DummyVecEnv's results, without its copies."""

from __future__ import annotations

import functools

import numpy as np
import pytest
from stable_baselines3.common.vec_env import DummyVecEnv

from snake_trex.envs.curriculum import TargetVelocityCurriculum
from snake_trex.rl import ppo
from snake_trex.rl.vec_env import LeanDummyVecEnv

SHORT = {"episode_length": 15}


def _fns(n: int) -> list:
    curriculum = TargetVelocityCurriculum(warmup_episodes=1)
    return [functools.partial(ppo._make_env, r, n, SHORT, curriculum) for r in range(n)]


def _run(venv, steps: int = 40) -> list:  # type: ignore[no-untyped-def]
    """Observations, rewards, dones and infos of ``steps`` random steps (episodes end twice)."""
    venv.seed(7)
    rng = np.random.default_rng(0)
    out = [venv.reset().tobytes()]
    for _ in range(steps):
        obs, rewards, dones, infos = venv.step(rng.uniform(-1.5, 1.5, (venv.num_envs, 8)))
        for info in infos:  # Monitor's wall-clock time of the episode is not a result
            info.get("episode", {}).pop("t", None)
        out.append((obs.tobytes(), rewards.tobytes(), dones.tobytes(), repr(infos)))
    venv.close()
    return out


@pytest.mark.parametrize("threads", [1, 2])
def test_same_bytes_as_sb3_dummy_vec_env(threads: int) -> None:
    ours = _run(LeanDummyVecEnv(_fns(4), threads=threads))
    theirs = _run(DummyVecEnv(_fns(4)))
    assert ours == theirs
    assert "terminal_observation" in theirs[SHORT["episode_length"]][3]  # resets were covered


def test_returned_infos_are_the_steps_own() -> None:
    """What a wrapper writes into a step's infos does not reach the next step's."""
    venv = LeanDummyVecEnv(_fns(2), threads=2)
    venv.reset()
    _, _, _, first = venv.step(np.zeros((2, 8)))
    first[0]["written"] = True
    _, _, _, second = venv.step(np.zeros((2, 8)))
    assert "written" not in second[0] and second[0] is not first[0]
    venv.close()


def test_threads_must_be_one_or_two() -> None:
    with pytest.raises(ValueError, match="threads"):
        LeanDummyVecEnv(_fns(2), threads=3)
