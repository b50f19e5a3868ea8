"""PrefNet (section 4.3), its persistence, training (table A.3) and learning on synthetic data."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import ValidationError

from snake_trex.envs.input_groups import SNAKE_GROUPS, input_mask
from snake_trex.evaluation.metrics import ndcg_of_returns, spearman
from snake_trex.preference.approaches import PreferenceDataset, build_dataset
from snake_trex.preference.prefnet import (
    PrefNet,
    PrefNetFileError,
    load_prefnet,
    predict_returns,
    predict_state_rewards,
    save_prefnet,
)
from snake_trex.preference.training import train_prefnet
from snake_trex.preference.trajectories import Trajectory, cumulative_rewards, split_train_test
from snake_trex.testing.params import paper_params, train_config
from snake_trex.testing.synthetic import (
    SyntheticConfig,
    make_preference_states,
    make_trajectories,
    true_reward,
)

torch.set_num_threads(1)


def _random_dataset(n: int = 60, k: int = 2, sub_len: int = 5, seed: int = 0) -> PreferenceDataset:
    states, labels = make_preference_states(n, k, sub_len, np.random.default_rng(seed))
    zeros = np.zeros((n, k), np.int64)
    return PreferenceDataset(states, labels, zeros, zeros, zeros, "pair" if k == 2 else "triplet")


# ------------------------------------------------------------------ the network


def test_prefnet_architecture() -> None:
    net = PrefNet()
    shapes = [tuple(p.shape) for p in net.parameters()]
    assert shapes == [(256, 27), (256,), (256, 256), (256,), (1, 256), (1,)]
    assert [type(m).__name__ for m in net.layers] == ["Linear", "ReLU", "Linear", "ReLU", "Linear"]
    with torch.no_grad():
        net.layers[4].bias.fill_(-3.0)
        out = net(torch.zeros(4, 27))
    assert torch.all(out < 0)  # no output activation


def test_forward_and_returns_shapes_and_sum() -> None:
    torch.manual_seed(0)
    net = PrefNet()
    x = torch.randn(3, 2, 50, 27)
    assert net(x).shape == (3, 2, 50)
    assert net(x[0, 0, 0]).shape == ()
    g = net.returns(x)
    assert g.shape == (3, 2)
    assert torch.allclose(g, net(x).sum(-1), rtol=1e-5, atol=1e-4)
    with pytest.raises(ValueError, match="27"):
        net(torch.zeros(3, 26))


def test_returns_gradient_matches_autograd_of_per_state_sum() -> None:
    # returns() has a hand-written backward; it must equal autograd's gradient of
    # the literal definition ĝ = Σ_t r̂(s_t), for the weights and the states.
    torch.manual_seed(1)
    net = PrefNet().double()
    w = torch.randn(2, 3, dtype=torch.float64)
    grads = []
    for use_returns in (True, False):
        x = torch.randn(
            2, 3, 7, 27, dtype=torch.float64, generator=torch.Generator().manual_seed(0)
        )
        x.requires_grad_(True)
        net.zero_grad()
        g = net.returns(x) if use_returns else net(x).sum(-1)
        (g * w).sum().backward()
        grads.append([p.grad.clone() for p in net.parameters()] + [x.grad.clone()])
    for a, b in zip(*grads, strict=True):
        assert torch.allclose(a, b, rtol=1e-10, atol=1e-12)


def test_returns_backward_twice_fails_loudly() -> None:
    # The fused backward reuses the saved activations in place, so a second backward
    # through the same graph must raise rather than give wrong gradients.
    net = PrefNet()
    g = net.returns(torch.randn(2, 2, 5, 27))
    g.sum().backward(retain_graph=True)
    with pytest.raises(RuntimeError, match="inplace"):
        g.sum().backward()


def test_predict_returns_matches_per_state_sums() -> None:
    torch.manual_seed(2)
    net = PrefNet()
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=5, length=40), np.random.default_rng(0)
    )
    odd = Trajectory(
        trajs[0].states[:13],
        trajs[0].distance[:13],
        trajs[0].reward[:13],
        trajs[0].power_reward[:13],
        999_999,
    )
    mixed = [*trajs, odd]
    predicted = predict_returns(net, mixed, batch_size=4)
    with torch.no_grad():
        expected = [float(net(torch.tensor(t.states)).double().sum()) for t in mixed]
    assert predicted.dtype == np.float64 and predicted.shape == (6,)
    assert predicted == pytest.approx(expected, rel=1e-5, abs=1e-4)
    stacked = np.stack([t.states for t in trajs])
    assert predict_returns(net, stacked) == pytest.approx(predicted[:5])
    assert predict_state_rewards(net, stacked).shape == (5, 40)
    assert net.training  # prediction does not leave the net in eval mode


# ------------------------------------------------------------------ input mask (issue 20 (g))


def _columns(groups: set[str] | tuple[str, ...]) -> list[int]:
    return [i for g in groups for i in range(*SNAKE_GROUPS[g])]


def _outputs(net: PrefNet, states: np.ndarray) -> list[np.ndarray]:
    """r̂ and ĝ of (M, λ, 27) states by every path: forward, returns with and without
    gradients (the fused backward's forward), predict_state_rewards."""
    x = torch.from_numpy(states)
    with torch.no_grad():
        plain = [net(x).numpy(), net.returns(x).numpy()]
    fused = net.returns(x).detach().numpy()  # the weights require grad: _SubtrajectoryReturns
    return [*plain, fused, predict_state_rewards(net, states)]


@settings(max_examples=25)
@given(
    st.sets(st.sampled_from(list(SNAKE_GROUPS)), min_size=1, max_size=len(SNAKE_GROUPS) - 1),
    st.integers(0, 2**31 - 1),
    st.booleans(),
)
def test_masked_inputs_do_not_change_r_hat(masked: set[str], seed: int, zscore: bool) -> None:
    rng = np.random.default_rng(seed)
    torch.manual_seed(seed)
    net = PrefNet()
    if zscore:
        net.set_input_normalization(rng.normal(2.0, 3.0, size=(40, 27)))
    states = rng.normal(size=(3, 6, 27)).astype(np.float32)
    other = states.copy()
    cols = _columns(masked)
    other[..., cols] = rng.normal(scale=100.0, size=other[..., cols].shape)
    # without the mask the perturbation shows in every path (the check below can fail)
    for a, b in zip(_outputs(net, states), _outputs(net, other), strict=True):
        assert not np.allclose(a, b)
    # the mask alone (first-layer weights untouched) ...
    net.input_mask.copy_(torch.tensor(input_mask(masked)))
    assert net.masks_inputs
    assert net.layers[0].weight[:, cols].abs().sum() > 0
    for a, b in zip(_outputs(net, states), _outputs(net, other), strict=True):
        np.testing.assert_array_equal(a, b)
    # ... and set_input_mask, which also zeroes the masked columns of the first layer
    net.set_input_mask(input_mask(masked))
    assert torch.count_nonzero(net.layers[0].weight[:, cols]) == 0
    for a, b in zip(_outputs(net, states), _outputs(net, other), strict=True):
        np.testing.assert_array_equal(a, b)
    # the fused backward: no gradient reaches a masked input
    x = torch.from_numpy(other).requires_grad_(True)
    net.returns(x).sum().backward()
    assert torch.count_nonzero(x.grad[..., cols]) == 0
    assert torch.count_nonzero(x.grad) > 0


def test_set_input_mask_refuses_a_bad_mask() -> None:
    net = PrefNet()
    for bad in (np.ones(26), np.full(27, 0.5)):
        with pytest.raises(ValueError, match="input mask"):
            net.set_input_mask(bad)
    assert not net.masks_inputs


# ------------------------------------------------------------------ persistence


def test_save_load_round_trip(tmp_path: Path) -> None:
    torch.manual_seed(3)
    net = PrefNet()
    path = tmp_path / "sub" / "prefnet.pt"
    save_prefnet(path, net)
    assert [p.name for p in path.parent.iterdir()] == ["prefnet.pt"]
    loaded = load_prefnet(path)
    assert not loaded.training
    for (name, a), (_, b) in zip(
        net.state_dict().items(), loaded.state_dict().items(), strict=True
    ):
        assert torch.equal(a, b), name
    # It is a plain state_dict readable with weights_only=True.
    state = torch.load(path, weights_only=True)
    assert set(state) == set(net.state_dict())
    assert not loaded.masks_inputs


def test_the_input_mask_is_saved_and_old_nets_load_unmasked(tmp_path: Path) -> None:
    torch.manual_seed(4)
    net = PrefNet()
    net.set_input_mask(input_mask(["heading", "servo_forces"]))
    save_prefnet(tmp_path / "masked.pt", net)
    loaded = load_prefnet(tmp_path / "masked.pt")
    assert torch.equal(loaded.input_mask, net.input_mask) and loaded.masks_inputs
    states = np.random.default_rng(0).normal(size=(4, 27)).astype(np.float32)
    np.testing.assert_array_equal(
        predict_state_rewards(loaded, states), predict_state_rewards(net, states)
    )
    # a net saved before the mask existed: all inputs kept
    state = {k: v for k, v in PrefNet().state_dict().items() if k != "input_mask"}
    torch.save(state, tmp_path / "old.pt")
    assert torch.equal(load_prefnet(tmp_path / "old.pt").input_mask, torch.ones(27))
    # a mask of the wrong shape, or not of zeros and ones, is refused
    for bad, message in (
        (torch.ones(26), r"input_mask has shape \(26,\)"),
        (torch.full((27,), 0.5), "input_mask must hold only 0"),
    ):
        torch.save({**state, "input_mask": bad}, tmp_path / "bad.pt")
        with pytest.raises(PrefNetFileError, match=rf"bad\.pt: {message}"):
            load_prefnet(tmp_path / "bad.pt")


class _NotWeights:
    pass


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (None, "does not exist"),
        (lambda p: p.write_bytes(b"garbage bytes"), "cannot read"),
        (lambda p: torch.save(PrefNet(hidden_dim=8).state_dict(), p), r"has shape \(8, 27\)"),
        (lambda p: torch.save({"w": torch.zeros(2)}, p), "keys do not match"),
        (lambda p: torch.save([torch.zeros(2)], p), "expected a state_dict"),
        (lambda p: torch.save(_NotWeights(), p), "cannot read"),
        (
            lambda p: torch.save(
                {
                    k: torch.full_like(v, float("nan")) if v.is_floating_point() else v
                    for k, v in PrefNet().state_dict().items()
                },
                p,
            ),
            "finite",
        ),
    ],
)
def test_load_errors_name_the_file(tmp_path: Path, make, message: str) -> None:
    path = tmp_path / "weights.pt"
    if make is not None:
        make(path)
    with pytest.raises(PrefNetFileError, match=rf"weights\.pt: .*{message}"):
        load_prefnet(path)


def test_load_truncated_file(tmp_path: Path) -> None:
    path = tmp_path / "full.pt"
    save_prefnet(path, PrefNet())
    data = path.read_bytes()
    cut = tmp_path / "cut.pt"
    cut.write_bytes(data[: len(data) // 2])
    with pytest.raises(PrefNetFileError, match=r"cut\.pt: cannot read"):
        load_prefnet(cut)


# ------------------------------------------------------------------ training


def test_train_config_comes_from_params_and_validates() -> None:
    from snake_trex.preference.train_config import TrainConfig

    config = train_config()
    assert config == paper_params().reward_net.train_config()
    with pytest.raises(ValidationError, match="Field required"):
        TrainConfig()  # no defaults: params.yaml is the one source of the values
    with pytest.raises(ValueError, match="hinge"):
        train_prefnet(_random_dataset(n=4), train_config(loss="hinge"))
    with pytest.raises(ValidationError):
        train_config(split_ratio=1.0)
    with pytest.raises(ValidationError):
        train_config(batch_size=0)
    assert config.masked_inputs == ()  # the thesis' net reads every input
    assert train_config(masked_inputs=["heading"]).masked_inputs == ("heading",)
    for bad, message in ((["servo"], "unknown input group"), (["heading"] * 2, "distinct")):
        with pytest.raises(ValidationError, match=message):
            train_config(masked_inputs=bad)


def test_training_is_deterministic_and_seed_dependent() -> None:
    ds = _random_dataset(n=50)
    config = train_config(epochs=2, batch_size=8)
    a, ha = train_prefnet(ds, config, seed=11)
    b, hb = train_prefnet(ds, config, seed=11)
    c, _ = train_prefnet(ds, config, seed=12)
    for name, tensor in a.state_dict().items():
        assert torch.equal(tensor, b.state_dict()[name]), name
    assert ha.train_loss == hb.train_loss and ha.val_loss == hb.val_loss
    assert not torch.equal(a.state_dict()["layers.0.weight"], c.state_dict()["layers.0.weight"])


def test_training_leaves_the_global_rng_alone() -> None:
    torch.manual_seed(123)
    expected = torch.rand(3)
    torch.manual_seed(123)
    train_prefnet(_random_dataset(n=20), train_config(epochs=1), seed=0)
    assert torch.equal(torch.rand(3), expected)


def test_history_and_logging(caplog: pytest.LogCaptureFixture) -> None:
    ds = _random_dataset(n=40, k=3)
    with caplog.at_level(logging.INFO, logger="snake_trex.preference.training"):
        net, history = train_prefnet(ds, train_config(epochs=3, batch_size=16), seed=0)
    assert (history.n_train, history.n_val) == (36, 4)
    for values in (history.train_loss, history.val_loss):
        assert len(values) == 3 and all(np.isfinite(values))
    for values in (history.train_accuracy, history.val_accuracy):
        assert len(values) == 3 and all(0.0 <= v <= 1.0 for v in values)
    assert history.kept_epoch == int(np.argmin(history.val_loss))
    assert sum("epoch 3/3" in r.getMessage() for r in caplog.records) == 1
    assert not net.training
    _, last = train_prefnet(ds, train_config(epochs=3, batch_size=16, keep="last"), seed=0)
    assert last.kept_epoch == 2
    assert set(history.to_dict()) >= {"train_loss", "val_loss", "train_accuracy", "val_accuracy"}


def test_kept_weights_reproduce_the_kept_epoch() -> None:
    ds = _random_dataset(n=40)
    config = train_config(epochs=4, batch_size=8, lr=1e-2)
    net, history = train_prefnet(ds, config, seed=5)
    # Rerun with as many epochs as were kept and compare the weights.
    rerun, _ = train_prefnet(
        ds, config.model_copy(update={"epochs": history.kept_epoch + 1, "keep": "last"}), seed=5
    )
    for name, tensor in net.state_dict().items():
        assert torch.equal(tensor, rerun.state_dict()[name]), name


@pytest.mark.parametrize("precision", ["highest", "medium"])
def test_matmul_precision_is_scoped_and_deterministic(precision: str) -> None:
    ds = _random_dataset(n=30)
    config = train_config(epochs=2, batch_size=8, matmul_precision=precision)
    before = torch.get_float32_matmul_precision()
    a, _ = train_prefnet(ds, config, seed=4)
    assert torch.get_float32_matmul_precision() == before
    b, _ = train_prefnet(ds, config, seed=4)
    for name, tensor in a.state_dict().items():
        assert torch.equal(tensor, b.state_dict()[name]), name


@pytest.mark.parametrize("weight_decay", [0.0, 0.1])
def test_training_with_masked_inputs(weight_decay: float) -> None:
    ds = _random_dataset(n=40)
    masked = ("heading", "servo_forces")
    config = train_config(epochs=2, batch_size=8, lr=1e-2, weight_decay=weight_decay)
    net, _ = train_prefnet(ds, config.model_copy(update={"masked_inputs": masked}), seed=3)
    plain, _ = train_prefnet(ds, config, seed=3)
    assert torch.equal(net.input_mask, torch.tensor(input_mask(masked)))
    assert not plain.masks_inputs
    cols = _columns(masked)
    assert torch.count_nonzero(net.layers[0].weight[:, cols]) == 0
    kept = [i for i in range(27) if i not in cols]
    assert not torch.equal(net.layers[0].weight[:, kept], plain.layers[0].weight[:, kept])
    states = ds.states[:5]
    other = states.copy()
    other[..., cols] += 50.0
    for a, b in zip(_outputs(net, states), _outputs(net, other), strict=True):
        np.testing.assert_array_equal(a, b)
    assert not np.allclose(
        predict_state_rewards(plain, states), predict_state_rewards(plain, other)
    )


def test_masked_inputs_need_the_snakes_observation() -> None:
    states, labels = make_preference_states(10, 2, 5, np.random.default_rng(0))
    zeros = np.zeros((10, 2), np.int64)
    ds = PreferenceDataset(states[..., :17], labels, zeros, zeros, zeros, "pair")
    with pytest.raises(ValueError, match="masked_inputs: the snake's input groups need 27"):
        train_prefnet(ds, train_config(epochs=1, masked_inputs=["heading"]))
    train_prefnet(ds, train_config(epochs=1))  # unmasked: any task's observation


def test_bradley_terry_refuses_triplets() -> None:
    with pytest.raises(ValueError, match=r"bradley_terry.*k = 3"):
        train_prefnet(_random_dataset(k=3), train_config(loss="bradley_terry", epochs=1))


# ------------------------------------------------------------------ learning works


@pytest.fixture(scope="module")
def synthetic_split() -> tuple[list[Trajectory], list[Trajectory]]:
    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=60, length=200), np.random.default_rng(0)
    )
    return split_train_test(trajs, n_train=40, n_test=20)


@pytest.mark.parametrize(
    ("approach", "loss", "accuracy"),
    [
        ("pair", "thesis_bce", 0.8),
        ("triplet", "thesis_bce", 0.8),
        ("naive_triplet", "thesis_bce", 0.8),
        ("pair", "bradley_terry", 0.8),
        ("triplet", "plackett_luce", 0.8),
        # the full order of three snippets by their trajectories' returns (chance: 1/6)
        ("trex_triplet", "plackett_luce", 0.6),
    ],
)
def test_prefnet_learns_to_rank_later_trajectories(
    synthetic_split: tuple[list[Trajectory], list[Trajectory]],
    approach: str,
    loss: str,
    accuracy: float,
) -> None:
    train, test = synthetic_split
    ds = build_dataset(train, approach, n_sub=50, sub_len=20, rng=np.random.default_rng(1))
    # Thesis learning rate and epochs; a smaller dataset and batch so that it runs in
    # seconds on one core.
    net, history = train_prefnet(ds, train_config(batch_size=16, loss=loss), seed=0)
    predicted = predict_returns(net, test)
    truth = cumulative_rewards(test)
    assert np.allclose(truth, [true_reward(t.states).sum() for t in test])
    assert ndcg_of_returns(predicted) > 0.95
    assert spearman(predicted, truth) > 0.9
    assert history.val_accuracy[history.kept_epoch] > accuracy


@pytest.mark.parametrize(
    ("masked", "learns"), [(("heading", "servo_forces"), True), (("joint_angles",), False)]
)
def test_a_masked_net_learns_only_from_what_it_sees(
    synthetic_split: tuple[list[Trajectory], list[Trajectory]],
    masked: tuple[str, ...],
    learns: bool,
) -> None:
    # the synthetic reward reads s_0..s_2 (joint angles' columns), the rest is noise: the
    # learning bar above is met without the other groups and missed without these
    train, test = synthetic_split
    ds = build_dataset(train, "pair", n_sub=50, sub_len=20, rng=np.random.default_rng(1))
    net, _ = train_prefnet(ds, train_config(batch_size=16, masked_inputs=masked), seed=0)
    rho = spearman(predict_returns(net, test), cumulative_rewards(test))
    assert (rho > 0.9) == learns


def test_untrained_network_fails_the_learning_bar(
    synthetic_split: tuple[list[Trajectory], list[Trajectory]],
) -> None:
    # The bar above is not trivially met: an untrained PrefNet misses it.
    _, test = synthetic_split
    torch.manual_seed(0)
    predicted = predict_returns(PrefNet(), test)
    assert spearman(predicted, cumulative_rewards(test)) < 0.9
