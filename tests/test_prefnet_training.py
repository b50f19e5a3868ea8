"""PrefNet (section 4.3), its persistence, training (table A.3) and learning on synthetic data."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest
import torch
from pydantic import ValidationError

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
                {k: torch.full_like(v, float("nan")) for k, v in PrefNet().state_dict().items()}, p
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
    ("approach", "loss"),
    [
        ("pair", "thesis_bce"),
        ("triplet", "thesis_bce"),
        ("naive_triplet", "thesis_bce"),
        ("pair", "bradley_terry"),
    ],
)
def test_prefnet_learns_to_rank_later_trajectories(
    synthetic_split: tuple[list[Trajectory], list[Trajectory]], approach: str, loss: str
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
    assert history.val_accuracy[history.kept_epoch] > 0.8


def test_untrained_network_fails_the_learning_bar(
    synthetic_split: tuple[list[Trajectory], list[Trajectory]],
) -> None:
    # The bar above is not trivially met: an untrained PrefNet misses it.
    _, test = synthetic_split
    torch.manual_seed(0)
    predicted = predict_returns(PrefNet(), test)
    assert spearman(predicted, cumulative_rewards(test)) < 0.9
