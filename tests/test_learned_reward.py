"""The agent's reward beyond one net (ensembles, bounds, control cost), PrefNet's input
normalisation, the learning-curve file and the reward probe."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from snake_trex.envs.input_groups import SNAKE_GROUPS, input_mask
from snake_trex.envs.snake import PlanarSnakeEnv
from snake_trex.evaluation.probe import (
    demonstration_groups,
    fixed_behaviours,
    format_probe,
    probe_rows,
)
from snake_trex.preference.prefnet import PrefNet, load_prefnet, predict_returns, save_prefnet
from snake_trex.rl.curves import CURVE_COLUMNS, format_curve, read_curve
from snake_trex.rl.learned_reward import (
    LearnedReward,
    NumpyPrefNet,
    bound_reward,
    combine_ensemble,
    control_cost,
    support_bound,
)
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

finite = st.floats(-1e3, 1e3, allow_nan=False)


@given(arrays(np.float64, st.tuples(st.integers(1, 5), st.integers(1, 20)), elements=finite))
def test_ensemble_mean_and_lower_bound(outputs: np.ndarray) -> None:
    mean = combine_ensemble(outputs, "mean", 1.0)
    np.testing.assert_allclose(mean, outputs.mean(axis=0))
    low = combine_ensemble(outputs, "lower_bound", 2.0)
    # mean - 2 std never exceeds the mean, and equals it where the nets agree
    assert (low <= mean + 1e-9).all()
    agree = np.ptp(outputs, axis=0) == 0
    np.testing.assert_allclose(low[agree], mean[agree])
    # a pessimistic bound is below the best net everywhere (k >= 1 std below the mean)
    assert (combine_ensemble(outputs, "lower_bound", 1.0) <= outputs.max(axis=0) + 1e-9).all()


def test_single_needs_one_net() -> None:
    np.testing.assert_array_equal(combine_ensemble(np.ones((1, 3)), "single", 1.0), np.ones(3))
    with pytest.raises(ValueError, match="one net"):
        combine_ensemble(np.ones((2, 3)), "single", 1.0)
    with pytest.raises(ValueError, match="shape"):
        combine_ensemble(np.ones(3), "mean", 1.0)


@given(arrays(np.float64, st.integers(1, 30), elements=finite), finite, finite)
def test_bound_stays_in_range(reward: np.ndarray, a: float, b: float) -> None:
    low, high = min(a, b), max(a, b)
    out = bound_reward(reward, low, high)
    assert ((out >= low) & (out <= high)).all()
    inside = (reward >= low) & (reward <= high)
    np.testing.assert_array_equal(out[inside], reward[inside])
    with pytest.raises(ValueError, match="low"):
        bound_reward(reward, high + 1.0, low)


@given(arrays(np.float64, st.tuples(st.integers(1, 6), st.just(8)), elements=finite))
def test_control_cost_is_c_times_squared_norm(actions: np.ndarray) -> None:
    cost = control_cost(actions, 0.05)
    np.testing.assert_allclose(cost, 0.05 * (actions**2).sum(axis=1))
    assert (cost >= 0).all() and (control_cost(actions, 0.0) == 0).all()


def _nets(n: int) -> tuple[PrefNet, ...]:
    nets = []
    for seed in range(n):
        torch.manual_seed(seed)
        nets.append(PrefNet())
    return tuple(nets)


def test_learned_reward_combines_bounds_and_costs() -> None:
    states = np.random.default_rng(0).normal(size=(16, 27)).astype(np.float32)
    actions = np.full((16, 8), 0.5)
    nets = _nets(3)
    single = LearnedReward(nets[:1])
    with torch.no_grad():
        direct = nets[0](torch.from_numpy(states)).numpy()
    np.testing.assert_allclose(single(states, None), direct, rtol=1e-6, atol=1e-7)
    mean = LearnedReward(nets, ensemble="mean")
    costly = LearnedReward(nets, ensemble="mean", ctrl_cost=0.1)
    np.testing.assert_allclose(costly(states, actions), mean(states, actions) - 0.2, rtol=1e-5)
    bounded = support_bound(mean, [states[:8]])
    low, high = bounded.bound
    r8 = mean.state_reward(states[:8])
    assert low == pytest.approx(r8.min()) and high == pytest.approx(r8.max())
    out = bounded(states, None)
    assert (out >= low - 1e-6).all() and (out <= high + 1e-6).all()
    assert bounded.describe()["bound"] == [low, high]


@pytest.mark.parametrize("normalize", [False, True])
def test_numpy_inference_is_torchs_reward_to_rounding(normalize: bool) -> None:
    """``inference: numpy`` computes the same r̂ (PrefNet, z-scored inputs, ensembles)."""
    rng = np.random.default_rng(1)
    states = rng.normal(scale=5.0, size=(32, 27)).astype(np.float32)
    nets = _nets(3)
    if normalize:
        for net in nets:
            net.set_input_normalization(rng.normal(loc=2.0, scale=3.0, size=(50, 27)))
    for ensemble in ("single", "mean", "lower_bound"):
        chosen = nets[:1] if ensemble == "single" else nets
        torch_r = LearnedReward(chosen, ensemble=ensemble)
        numpy_r = LearnedReward(chosen, ensemble=ensemble, inference="numpy")
        got, expected = numpy_r(states, None), torch_r(states, None)
        assert got.dtype == expected.dtype == np.float32
        np.testing.assert_allclose(got, expected, rtol=1e-5, atol=1e-6)
    assert LearnedReward(nets, inference="numpy").describe()["inference"] == "numpy"


@settings(max_examples=25)
@given(
    st.sets(st.sampled_from(list(SNAKE_GROUPS)), min_size=1, max_size=len(SNAKE_GROUPS) - 1),
    st.integers(0, 2**31 - 1),
    st.booleans(),
)
def test_numpy_inference_carries_the_input_mask(masked: set[str], seed: int, zscore: bool) -> None:
    """Issue 20 (g): the numpy twin of a masked net ignores the masked inputs too."""
    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    net = PrefNet()
    if zscore:
        net.set_input_normalization(rng.normal(2.0, 3.0, size=(40, 27)))
    states = rng.normal(scale=5.0, size=(16, 27)).astype(np.float32)
    other = states.copy()
    cols = [i for g in masked for i in range(*SNAKE_GROUPS[g])]
    other[:, cols] = rng.normal(scale=100.0, size=(16, len(cols)))
    unmasked = NumpyPrefNet.from_torch(net)
    assert unmasked.input_mask is None
    assert not np.allclose(unmasked(states), unmasked(other))  # the check below can fail
    net.input_mask.copy_(torch.tensor(input_mask(masked)))  # the mask alone, weights as they are
    twin = NumpyPrefNet.from_torch(net)
    np.testing.assert_array_equal(twin(states), twin(other))
    torch_r = LearnedReward((net,))
    numpy_r = LearnedReward((net,), inference="numpy")
    for x in (states, other):
        np.testing.assert_allclose(numpy_r(x, None), torch_r(x, None), rtol=1e-5, atol=1e-5)


def test_numpy_inference_needs_a_prefnet() -> None:
    with pytest.raises(ValueError, match="PrefNet"):
        LearnedReward((torch.nn.Linear(27, 1),), inference="numpy")
    with pytest.raises(ValueError, match="inference"):
        LearnedReward(_nets(1), inference="jax")  # type: ignore[arg-type]


def test_wrapper_reports_the_unnormalised_episode_learned_return() -> None:
    from snake_trex.rl.ppo import make_vec_env

    venv = LearnedRewardVecEnv(make_vec_env(2, {"episode_length": 5}), _nets(1)[0])
    venv.reset()
    total = np.zeros(2)
    for step in range(5):
        _, rewards, dones, infos = venv.step(np.zeros((2, 8), dtype=np.float32))
        total += rewards
        assert dones.all() == (step == 4)
    for i, info in enumerate(infos):
        assert info["episode_learned_return"] == pytest.approx(total[i], rel=1e-5)
        assert info["episode"]["episode_power_reward"] > 0


def test_input_normalization_is_saved_and_applied(tmp_path: Path) -> None:
    rng = np.random.default_rng(1)
    states = (rng.normal(size=(200, 27)) * 30 + 5).astype(np.float32)
    torch.manual_seed(0)
    net = PrefNet()
    raw = predict_returns(net, states[None])
    assert not net.normalizes_inputs
    net.set_input_normalization(states)
    assert net.normalizes_inputs
    z = (states - states.mean(axis=0)) / states.std(axis=0)
    with torch.no_grad():
        expected = net.layers(torch.from_numpy(z.astype(np.float32))).sum()
    assert predict_returns(net, states[None])[0] == pytest.approx(float(expected), rel=1e-4)
    assert predict_returns(net, states[None])[0] != pytest.approx(raw[0], rel=1e-3)
    # returns() (the training path) applies the same normalisation as forward()
    with torch.no_grad():
        g = net.returns(torch.from_numpy(states)[None])
    assert float(g[0]) == pytest.approx(float(expected), rel=1e-4)
    save_prefnet(tmp_path / "z.pt", net)
    loaded = load_prefnet(tmp_path / "z.pt")
    assert loaded.normalizes_inputs
    assert predict_returns(loaded, states[None])[0] == predict_returns(net, states[None])[0]


def test_nets_saved_without_normalization_buffers_still_load(tmp_path: Path) -> None:
    net = PrefNet()
    state = {k: v for k, v in net.state_dict().items() if not k.startswith("input_")}
    torch.save(state, tmp_path / "old.pt")
    loaded = load_prefnet(tmp_path / "old.pt")
    assert not loaded.normalizes_inputs


def test_curve_round_trip(tmp_path: Path) -> None:
    rows = [
        {
            "timestep": 1000,
            "episode": 0,
            "target_velocity": 0.1,
            "learned_return": float("nan"),
            "ground_truth_return": 12.5,
            "distance": -0.25,
            "power_reward": 900.0,
            "action_std": 0.37,
        },
    ]
    path = tmp_path / "c.tsv"
    path.write_text(format_curve(rows))
    curve = read_curve(path)
    assert tuple(curve) == CURVE_COLUMNS
    assert np.isnan(curve["learned_return"][0]) and curve["distance"][0] == -0.25
    path.write_text("not\ta curve\n")
    with pytest.raises(ValueError, match="not a learning curve"):
        read_curve(path)


def test_probe_scores_every_behaviour_with_every_net() -> None:
    env = PlanarSnakeEnv(episode_length=50)
    behaviours = fixed_behaviours(env, 50, 0.1, 0.37, seed=0)
    assert set(behaviours) == {"zero_action", "action_noise", "gait_forward", "gait_reversed"}
    # standing still travels nothing; the gait run backwards moves the other way
    assert abs(behaviours["zero_action"].cumulative_distance) < 1e-3
    assert behaviours["gait_forward"].cumulative_distance > 0
    assert behaviours["gait_reversed"].cumulative_distance < 0
    config = SyntheticConfig(n_trajectories=20, length=50)
    train = make_trajectories(config, np.random.default_rng(0))
    groups = demonstration_groups(train)
    assert [len(groups[k]) for k in ("demos_early", "demos_middle", "demos_late")] == [2, 2, 2]
    assert groups["demos_early"][0].timestep < groups["demos_late"][0].timestep
    all_behaviours = {k: [v] for k, v in behaviours.items()} | groups
    nets = _nets(2)
    scorers = {f"n{i}": (lambda s, n=n: predict_returns(n, s)) for i, n in enumerate(nets)}
    rows = probe_rows(scorers, all_behaviours)
    assert len(rows) == 2 * len(all_behaviours)
    row = next(r for r in rows if r.net == "n1" and r.behaviour == "demos_late")
    expected = predict_returns(nets[1], np.stack([t.states for t in groups["demos_late"]]))
    assert row.g_hat == pytest.approx(float(expected.mean()))
    assert format_probe(rows).count("\n") == len(rows) + 1


def test_controls_audit_verdicts() -> None:
    from snake_trex.evaluation.controls import (
        Stat,
        control_rows,
        indistinguishable,
        render_controls,
    )

    control = Stat(mean=1.4, std=0.5)
    assert indistinguishable(2.9, control) and not indistinguishable(2.91, control)
    assert indistinguishable(-0.1, control) and not indistinguishable(-0.11, control)
    stats = {"distance": Stat(1.4, 0.5), "power_reward": Stat(586.0, 5.5)}
    controls = {"untrained_log_std_0": {"sampled": stats}, "ground_truth": {"sampled": stats}}
    printed = {"table_5_4": {"pair": 6.76}, "table_5_3": {"pair": 590.0}}
    ours = {"mean_action": {"distance": {"pair": 1.0}, "power_reward": {"pair": 900.0}}}
    rows = control_rows(printed, ours, controls)
    by = {(r.table, r.source): r for r in rows}
    # only untrained controls judge; the ground-truth control is shown, not used as a null
    assert set(by["table_5_4", "thesis"].verdicts) == {"untrained_log_std_0/sampled"}
    assert by["table_5_4", "thesis"].verdicts["untrained_log_std_0/sampled"] is False
    assert by["table_5_3", "thesis"].verdicts["untrained_log_std_0/sampled"] is True
    assert by["table_5_4", "ours (mean_action)"].verdicts["untrained_log_std_0/sampled"] is True
    text = render_controls(rows, controls)
    assert "Of the thesis' 2 printed agent means, 1 are indistinguishable" in text
    assert "table_5_3 pair" in text
