"""LeanPPO (snake_trex.rl.ppo_update): its torch update against SB3's, and its numpy update."""

from __future__ import annotations

import contextlib

import numpy as np
import pytest
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.vec_env import VecNormalize

from snake_trex.rl.ppo import make_ppo, make_vec_env
from snake_trex.rl.ppo_update import LeanPPO
from snake_trex.testing.params import ppo_config
from snake_trex.testing.ppo import sb3_ppo

SHORT = {"episode_length": 100}
TINY = ppo_config(
    total_timesteps=1024,
    n_steps_total=512,
    n_envs=4,
    n_epochs=2,
    batch_size=64,
    update="torch",
    inference="torch",
)


def _model(update: str, seed: int = 3, sb3: bool = False):  # type: ignore[no-untyped-def]
    config = TINY.model_copy(update={"update": update})
    env = VecNormalize(make_vec_env(config.n_envs, SHORT), norm_reward=False)
    with sb3_ppo() if sb3 else contextlib.nullcontext():  # sb3: SB3's own PPO class
        return make_ppo(env, config, seed)


def _params(model) -> dict[str, torch.Tensor]:  # type: ignore[no-untyped-def]
    return {k: v.clone() for k, v in model.policy.state_dict().items()}


def _trained(
    update: str, seed: int = 3, sb3: bool = False
) -> tuple[dict[str, torch.Tensor], object]:
    model = _model(update, seed, sb3)
    model.learn(total_timesteps=TINY.total_timesteps)
    return _params(model), model


def test_torch_update_is_byte_identical_to_sb3() -> None:
    ours, model = _trained("torch")
    assert isinstance(model, LeanPPO)
    theirs, model = _trained("torch", sb3=True)
    assert type(model) is PPO
    assert ours.keys() == theirs.keys()
    assert all(torch.equal(ours[k], theirs[k]) for k in ours)


def test_numpy_update_is_close_to_sb3_and_deterministic() -> None:
    """Same algorithm: after two updates the parameters differ from SB3's only by rounding."""
    ours, model = _trained("numpy")
    again, _ = _trained("numpy")
    theirs, _ = _trained("torch", sb3=True)
    initial = _params(_model("numpy"))  # the same seed: the parameters before training
    assert all(torch.equal(ours[k], again[k]) for k in ours)
    moved = max(float((theirs[k] - initial[k]).abs().max()) for k in ours)
    diff = max(float((ours[k] - theirs[k]).abs().max()) for k in ours)
    assert moved > 1e-3 and diff < 1e-3 * moved
    # Adam's moments live in the torch optimizer's state, so a saved model is complete.
    state = model.policy.optimizer.state_dict()["state"]
    assert len(state) == len(list(model.policy.parameters()))
    updates = TINY.total_timesteps // TINY.n_steps_total  # 2 iterations of 8 minibatches
    steps = updates * TINY.n_epochs * TINY.n_steps_total // TINY.batch_size
    assert steps == 32 and all(float(s["step"]) == steps for s in state.values())


def test_numpy_update_saves_and_loads(tmp_path) -> None:  # type: ignore[no-untyped-def]
    params, model = _trained("numpy")
    model.save(tmp_path / "agent.zip")
    loaded = PPO.load(tmp_path / "agent.zip", device="cpu")
    state = loaded.policy.state_dict()
    assert all(torch.equal(params[k], state[k]) for k in params)
    assert not hasattr(loaded, "_flat") or loaded._flat is None


def test_lean_ppo_refuses_what_a1_a2_do_not_have() -> None:
    env = make_vec_env(1, SHORT)
    with pytest.raises(ValueError, match="update"):
        LeanPPO("MlpPolicy", env, update="jax")
    with pytest.raises(ValueError, match="target_kl"):
        LeanPPO("MlpPolicy", env, target_kl=0.01)


def test_numpy_forward_is_sb3s_forward_to_rounding() -> None:
    """Same noise (torch's generator), same mean: actions, values, log-probs to rounding."""
    from snake_trex.rl.ppo_update import _numpy_forward, _numpy_values, _policy_params

    model = _model("torch")
    policy = model.policy
    views = {name: p.detach().numpy() for name, p in policy.named_parameters()}
    params = _policy_params(policy, views, views["log_std"][:0], "inference")
    obs = torch.as_tensor(torch.randn(16, 27, generator=torch.Generator().manual_seed(1)))
    for deterministic in (False, True):
        torch.manual_seed(5)
        with torch.no_grad():
            expected = policy(obs, deterministic=deterministic)
        torch.manual_seed(5)
        got = _numpy_forward(params, obs, deterministic=deterministic)
        for e, g in zip(expected, got, strict=True):
            assert e.shape == g.shape and e.dtype == g.dtype
            torch.testing.assert_close(g, e, rtol=1e-5, atol=1e-5)
    with torch.no_grad():
        torch.testing.assert_close(_numpy_values(params, obs), policy.predict_values(obs))


def test_numpy_inference_rolls_out_as_torch_and_leaves_the_policy_alone() -> None:
    """The first roll-out's buffer matches torch inference's; the policy keeps its methods."""
    buffers = {}
    for inference in ("torch", "numpy"):
        config = TINY.model_copy(update={"inference": inference, "total_timesteps": 512})
        env = VecNormalize(make_vec_env(config.n_envs, SHORT), norm_reward=False)
        model = make_ppo(env, config, seed=3)
        model.learn(total_timesteps=config.total_timesteps)
        assert "forward" not in vars(model.policy) and "predict_values" not in vars(model.policy)
        buffers[inference] = model.rollout_buffer
    ours, theirs = buffers["numpy"], buffers["torch"]
    for field in ("actions", "values", "log_probs", "returns"):
        np.testing.assert_allclose(getattr(ours, field), getattr(theirs, field), atol=1e-3)
    again = make_ppo(
        VecNormalize(make_vec_env(TINY.n_envs, SHORT), norm_reward=False),
        TINY.model_copy(update={"inference": "numpy", "total_timesteps": 512}),
        seed=3,
    )
    again.learn(total_timesteps=512)
    assert np.array_equal(again.rollout_buffer.actions, ours.actions)  # deterministic


def test_lean_ppo_refuses_an_unknown_inference() -> None:
    with pytest.raises(ValueError, match="inference"):
        LeanPPO("MlpPolicy", make_vec_env(1, SHORT), inference="jax")
