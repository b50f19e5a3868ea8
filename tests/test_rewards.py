"""Property tests of the ground-truth reward, eqs. 2.28a-2.30a."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import assume, given
from hypothesis import strategies as st

from snake_trex.envs.rewards import A1, ground_truth_reward, power_reward, velocity_reward

finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6)
speeds = st.floats(min_value=-5.0, max_value=5.0, allow_nan=False)
targets = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)
p_hats = st.floats(min_value=-2.0, max_value=3.0, allow_nan=False)


@given(v=finite, vt=finite)
def test_velocity_reward_in_unit_interval(v: float, vt: float) -> None:
    r = velocity_reward(v, vt)
    assert math.isfinite(r) and 0.0 <= r <= 1.0


@given(vt=targets)
def test_velocity_reward_is_one_exactly_at_target(vt: float) -> None:
    assert velocity_reward(vt, vt) == 1.0


@given(v=speeds, vt=targets)
def test_velocity_reward_below_one_off_target(v: float, vt: float) -> None:
    # Off target by more than float resolution of 1 - |v_t - v| / a1 (about 1e-16 * a1).
    assume(abs(v - vt) > 1e-12)
    assert velocity_reward(v, vt) < 1.0


@given(vt=targets, e1=st.floats(0, 1), e2=st.floats(0, 1), sign=st.sampled_from([-1, 1]))
def test_velocity_reward_non_increasing_in_error(
    vt: float, e1: float, e2: float, sign: int
) -> None:
    small, large = sorted((e1, e2))
    assert velocity_reward(vt + sign * small, vt) >= velocity_reward(vt + sign * large, vt)


@given(vt=targets, err=st.floats(min_value=A1, max_value=1e3), sign=st.sampled_from([-1, 1]))
def test_velocity_reward_zero_beyond_a1(vt: float, err: float, sign: int) -> None:
    v = vt + sign * err
    assume(abs(vt - v) >= A1)  # the error actually realised after rounding v
    assert velocity_reward(v, vt) == 0.0


@given(p=finite)
def test_power_reward_bounded(p: float) -> None:
    r = power_reward(p, r_max=1.0)
    assert math.isfinite(r) and 0.0 <= r <= 1.0
    assert 0.0 <= power_reward(p, r_max=2.5) <= 2.5


def test_power_reward_max_at_zero_power() -> None:
    assert power_reward(0.0) == 1.0
    assert power_reward(0.0, r_max=3.0) == 3.0
    assert power_reward(1.0) == 0.0


@given(p1=p_hats, p2=p_hats)
def test_power_reward_non_increasing(p1: float, p2: float) -> None:
    lo, hi = sorted((p1, p2))
    assert power_reward(lo) >= power_reward(hi)


@given(v=finite, vt=finite, p=finite)
def test_total_is_product(v: float, vt: float, p: float) -> None:
    r = ground_truth_reward(v, vt, p)
    assert math.isfinite(r)
    assert r == velocity_reward(v, vt) * power_reward(p)


@given(
    v=st.lists(speeds, min_size=1, max_size=20),
    p=st.floats(min_value=0.0, max_value=1.0),
    vt=targets,
)
def test_vectorised_matches_scalar(v: list[float], p: float, vt: float) -> None:
    arr = velocity_reward(np.array(v), vt)
    assert np.allclose(arr, [velocity_reward(x, vt) for x in v])
    tot = ground_truth_reward(np.array(v), vt, np.full(len(v), p))
    assert np.allclose(tot, [ground_truth_reward(x, vt, p) for x in v])


def test_known_values() -> None:
    # eq. 2.28a: half the tolerance a1 off -> 0.5 ** 5; eq. 2.29a: (1 - 0.5) ** (1 / 0.36)
    assert math.isclose(velocity_reward(0.2, 0.1), 0.5**5)
    assert math.isclose(power_reward(0.5), 0.5 ** (1 / 0.36))
