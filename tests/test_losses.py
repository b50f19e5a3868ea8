"""Losses on predicted returns (section 4.3, eq. 2.23a; T-REX's Bradley-Terry; the listwise
Plackett-Luce) and accuracy."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from snake_trex.preference.labels import label_pairs, label_ranks, label_triplets
from snake_trex.preference.losses import (
    LOSSES,
    PLACKETT_LUCE_MAX_K,
    Loss,
    accuracy,
    get_loss,
    register_loss,
    tuple_correct,
)
from snake_trex.testing.strategies import distinct_timesteps, finite_floats, g_hat_and_labels

torch.set_num_threads(1)

# (loss name, tuple size) combinations the losses are defined for.
CASES = [
    ("thesis_bce", 2),
    ("thesis_bce", 3),
    ("bradley_terry", 2),
    ("plackett_luce", 2),
    ("plackett_luce", 3),
]


def _tensors(data: tuple[np.ndarray, np.ndarray]) -> tuple[torch.Tensor, torch.Tensor]:
    g, y = data
    return torch.tensor(g, dtype=torch.float64, requires_grad=True), torch.tensor(y)


@pytest.mark.parametrize(("name", "k"), CASES)
@given(data=st.data())
def test_losses_have_finite_values_and_gradients(name: str, k: int, data: st.DataObject) -> None:
    hard = name == "bradley_terry"
    g, y = _tensors(data.draw(g_hat_and_labels(k, bound=1e4, hard=hard)))
    value = get_loss(name)(g, y)
    value.backward()
    assert torch.isfinite(value)
    # a negative log-likelihood is >= 0; in float64 only up to rounding at ĝ's scale (found:
    # -5.6e-17 for ĝ = (35, 0, 1), labels (1, 0, 0), whose two tied orders sum to 1 - ulp)
    assert value >= -64 * torch.finfo(torch.float64).eps * (1.0 + float(g.detach().abs().max()))
    assert torch.all(torch.isfinite(g.grad))


@pytest.mark.parametrize(("name", "k"), CASES)
@given(data=st.data())
def test_descent_raises_preferred_returns_relative_to_the_others(
    name: str, k: int, data: st.DataObject
) -> None:
    hard = name == "bradley_terry"
    g, y = _tensors(data.draw(g_hat_and_labels(k, bound=10.0, hard=hard)))
    get_loss(name)(g, y).backward()
    with torch.no_grad():
        stepped = g - 0.1 * g.grad
    before = g.detach()
    for row in range(y.shape[0]):
        for a in range(k):
            for b in range(k):
                if y[row, a] == 1 and y[row, b] == 0:
                    gap_before = before[row, a] - before[row, b]
                    gap_after = stepped[row, a] - stepped[row, b]
                    assert gap_after > gap_before


@pytest.mark.parametrize(("name", "k"), CASES)
@given(data=st.data(), margin=st.floats(0.0, 30.0))
def test_loss_falls_toward_zero_as_the_margin_grows(
    name: str, k: int, data: st.DataObject, margin: float
) -> None:
    _, y_np = data.draw(g_hat_and_labels(k, hard=True))
    y = torch.tensor(y_np)
    loss = get_loss(name)

    def at(m: float) -> float:
        # Preferred members at +m/2, the others at -m/2: the margin between them is m.
        return float(loss((y - 0.5) * m, y))

    assert at(margin + 1.0) < at(margin)
    assert at(margin) <= at(0.0)
    assert at(40.0) < 1e-8


def test_bce_with_a_tie_label_falls_to_its_entropy_floor() -> None:
    y = torch.tensor([[0.0, 0.5, 1.0]], dtype=torch.float64)
    floor = math.log(2) / 3  # the 0.5 member's BCE is at least log 2
    g = (y - 0.5) * 2 * 40.0
    assert float(get_loss("thesis_bce")(g, y)) == pytest.approx(floor, abs=1e-8)


def test_thesis_bce_is_sigmoid_then_eq_2_23a() -> None:
    g = torch.tensor([[0.3, -1.2], [2.0, 0.1]], dtype=torch.float64)
    y = torch.tensor([[0.0, 1.0], [1.0, 0.0]], dtype=torch.float64)
    p = torch.sigmoid(g)
    expected = -(y * torch.log(p) + (1 - y) * torch.log(1 - p)).mean()
    assert float(get_loss("thesis_bce")(g, y)) == pytest.approx(float(expected))


def test_bradley_terry_is_softmax_cross_entropy() -> None:
    g = torch.tensor([[0.3, -1.2], [2.0, 0.1]], dtype=torch.float64)
    y = torch.tensor([[0.0, 1.0], [1.0, 0.0]], dtype=torch.float64)
    expected = -(torch.log_softmax(g, dim=1) * y).sum(dim=1).mean()
    assert float(get_loss("bradley_terry")(g, y)) == pytest.approx(float(expected))
    # Invariant to shifting both returns, unlike the thesis' BCE.
    assert float(get_loss("bradley_terry")(g + 5, y)) == pytest.approx(float(expected))
    assert float(get_loss("thesis_bce")(g + 5, y)) != pytest.approx(
        float(get_loss("thesis_bce")(g, y))
    )


def test_bradley_terry_is_restricted_to_one_hot_pairs() -> None:
    bt = get_loss("bradley_terry")
    with pytest.raises(ValueError, match=r"tuple sizes \[2\] only, got k = 3"):
        bt(torch.zeros(1, 3), torch.tensor([[0.0, 1.0, 1.0]]))
    with pytest.raises(ValueError, match="one-hot"):
        bt(torch.zeros(1, 2), torch.tensor([[1.0, 1.0]]))
    with pytest.raises(ValueError, match=r"\(B, k\)"):
        bt(torch.zeros(2), torch.zeros(2))


def test_loss_registry() -> None:
    assert {"thesis_bce", "bradley_terry", "plackett_luce"} <= set(LOSSES)
    with pytest.raises(ValueError, match=r"unknown loss 'hinge'.*bradley_terry.*thesis_bce"):
        get_loss("hinge")
    extra = Loss(name="test_only_zero", fn=lambda g, y: (g * 0).sum())
    try:
        register_loss(extra)
        assert get_loss("test_only_zero") is extra
        with pytest.raises(ValueError, match="already registered"):
            register_loss(extra)
    finally:
        LOSSES.pop("test_only_zero", None)


def test_tuple_accuracy_definition() -> None:
    g = torch.tensor([[1.0, 2.0], [2.0, 1.0], [1.0, 1.0]])
    y = torch.tensor([[0.0, 1.0], [0.0, 1.0], [0.0, 1.0]])
    assert tuple_correct(g, y).tolist() == [True, False, False]  # ties are not correct
    assert accuracy(g, y) == pytest.approx(1 / 3)
    # Triplet [0, 1, 1]: only the 0 member must be lowest; the 1s are not compared.
    y3 = torch.tensor([[0.0, 1.0, 1.0]] * 3)
    g3 = torch.tensor([[0.0, 5.0, 3.0], [0.0, 3.0, 5.0], [4.0, 3.0, 5.0]])
    assert tuple_correct(g3, y3).tolist() == [True, True, False]
    # Triplet [0, 0.5, 1]: the full order must match.
    y4 = torch.tensor([[0.0, 0.5, 1.0]] * 2)
    g4 = torch.tensor([[0.0, 1.0, 2.0], [0.0, 2.0, 1.0]])
    assert tuple_correct(g4, y4).tolist() == [True, False]


# ------------------------------------------------------------------ Plackett-Luce

PL = get_loss("plackett_luce")


@st.composite
def returns_and_orders(
    draw: st.DrawFn, k: int, bound: float = 10.0, ties: bool = True
) -> tuple[torch.Tensor, torch.Tensor]:
    """ĝ (B, k) float64 and labels (B, k) that order every tuple: with ``ties`` eq. 4.1a /
    4.2a of distinct timesteps (k = 2, 3; weak orders for triplets), else the members'
    ranks (:func:`label_ranks`, strict orders, any k)."""
    b = draw(st.integers(1, 5))
    keys = np.array([draw(distinct_timesteps(k, 1000)) for _ in range(b)])
    weak = label_pairs if k == 2 else label_triplets
    labels = weak(keys) if ties else label_ranks(keys)
    g = draw(hnp.arrays(np.float64, labels.shape, elements=finite_floats(-bound, bound)))
    return torch.tensor(g, requires_grad=True), torch.tensor(labels, dtype=torch.float64)


def _probability(g: torch.Tensor, labels: list[float]) -> float:
    """P(labels' order | ĝ) of one tuple, from the loss."""
    return math.exp(-float(PL(g[None, :], torch.tensor([labels], dtype=torch.float64))))


@settings(deadline=None, max_examples=30)
@given(data=st.data(), k=st.integers(2, 4))
def test_plackett_luce_gradients_match_finite_differences(data: st.DataObject, k: int) -> None:
    g, y = data.draw(returns_and_orders(k, bound=5.0, ties=k < 4))
    assert torch.autograd.gradcheck(lambda x: PL(x, y), (g,), eps=1e-6, atol=1e-6)


@given(data=st.data(), k=st.integers(2, 4), shift=finite_floats(-1e3, 1e3))
def test_plackett_luce_ignores_a_common_shift_and_its_gradient_sums_to_zero(
    data: st.DataObject, k: int, shift: float
) -> None:
    g, y = data.draw(returns_and_orders(k, ties=k < 4))
    value = PL(g, y)
    value.backward()
    assert float(PL(g.detach() + shift, y)) == pytest.approx(
        float(value.detach()), rel=1e-9, abs=1e-9
    )
    assert torch.allclose(g.grad.sum(dim=1), torch.zeros(g.shape[0], dtype=g.dtype), atol=1e-12)


@given(data=st.data())
def test_plackett_luce_of_pairs_is_bradley_terry(data: st.DataObject) -> None:
    g_np, y_np = data.draw(g_hat_and_labels(2, bound=1e3, hard=True))
    g1 = torch.tensor(g_np, requires_grad=True)
    g2 = torch.tensor(g_np, requires_grad=True)
    y = torch.tensor(y_np)
    pl, bt = PL(g1, y), get_loss("bradley_terry")(g2, y)
    pl.backward()
    bt.backward()
    assert float(pl.detach()) == pytest.approx(float(bt.detach()), rel=1e-12, abs=1e-12)
    assert torch.allclose(g1.grad, g2.grad, rtol=1e-10, atol=1e-12)


@given(data=st.data(), k=st.integers(2, 4))
def test_plackett_luce_follows_a_permutation_of_the_members(data: st.DataObject, k: int) -> None:
    g, y = data.draw(returns_and_orders(k, ties=k < 4))
    perm = torch.tensor(data.draw(st.permutations(range(k))))
    with torch.no_grad():
        assert float(PL(g[:, perm], y[:, perm])) == pytest.approx(float(PL(g, y)), rel=1e-12)


@given(g=hnp.arrays(np.float64, st.integers(2, 4), elements=finite_floats(-8.0, 8.0)))
def test_plackett_luce_probabilities_of_every_order_sum_to_one(g: np.ndarray) -> None:
    k = g.size
    gt = torch.tensor(g)
    total = sum(
        _probability(gt, list(map(float, ranks))) for ranks in itertools.permutations(range(k))
    )
    assert total == pytest.approx(1.0, rel=1e-9)


@given(g=hnp.arrays(np.float64, 3, elements=finite_floats(-8.0, 8.0)))
def test_plackett_luce_of_a_triplet_by_hand_and_its_tie_rule(g: np.ndarray) -> None:
    a, b, c = np.exp(g)
    total = a + b + c
    gt = torch.tensor(g)
    # strict: c first, then b, then a
    assert _probability(gt, [0.0, 0.5, 1.0]) == pytest.approx(c / total * b / (a + b))
    # eq. 4.2a's [0, 1, 1]: a drawn last, whichever of b, c comes first
    last = b / total * c / (a + c) + c / total * b / (a + b)
    assert _probability(gt, [0.0, 1.0, 1.0]) == pytest.approx(last)
    assert _probability(gt, [0.0, 1.0, 1.0]) == pytest.approx(
        _probability(gt, [0.0, 0.5, 1.0]) + _probability(gt, [0.0, 1.0, 0.5])
    )
    # [0, 0, 1]: c drawn first (T-REX's softmax)
    assert _probability(gt, [0.0, 0.0, 1.0]) == pytest.approx(c / total)


def test_plackett_luce_refuses_labels_that_give_no_order_and_large_tuples() -> None:
    with pytest.raises(ValueError, match=r"1 tuple\(s\) whose labels are all equal give no order"):
        PL(torch.zeros(2, 3), torch.tensor([[0.0, 1.0, 1.0], [1.0, 1.0, 1.0]]))
    with pytest.raises(ValueError, match="finite"):
        PL(torch.zeros(1, 2), torch.tensor([[0.0, float("nan")]]))
    k = PLACKETT_LUCE_MAX_K + 1
    with pytest.raises(ValueError, match=f"got k = {k}"):
        PL(torch.zeros(1, k), torch.arange(k, dtype=torch.float32)[None, :])
    assert PL.needs_order and not get_loss("thesis_bce").needs_order
