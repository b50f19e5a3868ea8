"""The occlusion attribution of r̂ to the snake's input groups (issue 20 (g))."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from snake_trex.envs.snake import OBS_DIM, PlanarSnakeEnv
from snake_trex.evaluation.attribution import SNAKE_GROUPS, attribute, format_attribution, occlude


def test_the_groups_tile_the_snake_observation_in_its_order() -> None:
    from snake_trex.envs import input_groups

    # one table for the attribution and the input mask (issue 20 (g))
    assert SNAKE_GROUPS is input_groups.SNAKE_GROUPS and input_groups.SNAKE_OBS_DIM == OBS_DIM
    edges = list(SNAKE_GROUPS.values())
    assert edges[0][0] == 0 and edges[-1][1] == OBS_DIM
    assert all(a[1] == b[0] for a, b in itertools.pairwise(edges))
    env = PlanarSnakeEnv()
    obs, _ = env.reset(seed=0, options={"target_velocity": 0.15})
    lo, hi = SNAKE_GROUPS["target_velocity"]
    assert obs[lo:hi] == pytest.approx([0.15])


def _linear(weights: np.ndarray):  # type: ignore[no-untyped-def]
    return lambda states: states.astype(float) @ weights


def test_an_exploited_group_explains_the_whole_advantage() -> None:
    rng = np.random.default_rng(0)
    demos = rng.normal(size=(500, OBS_DIM)).astype(np.float32)
    agent = demos[:100].copy()
    lo, hi = SNAKE_GROUPS["servo_forces"]
    agent[:, lo:hi] += 3.0  # the agent differs from the demonstrations only there
    weights = np.zeros(OBS_DIM)
    weights[lo:hi] = 1.0  # and r̂ reads only the servo forces
    rows = {r.group: r for r in attribute(_linear(weights), agent, demos)}
    assert rows["servo_forces"].explained == pytest.approx(1.0)
    assert rows["servo_forces"].share == pytest.approx(1.0)
    assert rows["joint_angles"].explained == pytest.approx(0.0, abs=1e-9)
    on_demos = attribute(_linear(weights), demos, demos)
    assert all(math.isnan(r.explained) for r in on_demos)


@given(st.integers(0, 2**31 - 1))
def test_shares_sum_to_one_and_occlusion_leaves_other_groups(seed: int) -> None:
    rng = np.random.default_rng(seed)
    demos = rng.normal(size=(50, OBS_DIM)).astype(np.float32)
    states = rng.normal(size=(20, OBS_DIM)).astype(np.float32)
    weights = rng.normal(size=OBS_DIM)
    rows = attribute(lambda s: np.tanh(s.astype(float) @ weights), states, demos)
    assert sum(r.share for r in rows) == pytest.approx(1.0)
    lo, hi = SNAKE_GROUPS["heading"]
    out = occlude(states, (lo, hi), demos.mean(axis=0))
    assert np.array_equal(
        np.delete(out, np.s_[lo:hi], axis=1), np.delete(states, np.s_[lo:hi], axis=1)
    )


def test_format_attribution_and_bad_shapes() -> None:
    demos = np.ones((4, OBS_DIM), np.float32)
    rows = attribute(lambda s: s.sum(axis=1), demos, demos)
    text = format_attribution({("pair_0", "demonstrations"): rows})
    assert text.splitlines()[0] == "net,states,group,share,mean_change,explained"
    assert len(text.splitlines()) == 1 + len(SNAKE_GROUPS)
    with pytest.raises(ValueError):
        attribute(lambda s: s.sum(axis=1), demos[0], demos)


def test_a_constant_input_is_occluded_by_itself() -> None:
    # 200,000 float32 rows of 0.1: a float32 mean drifts to 0.0998, which a net that is
    # steep along an input it never saw vary would read as an "explained" advantage
    rng = np.random.default_rng(1)
    demos = rng.normal(size=(200_000, OBS_DIM)).astype(np.float32)
    lo = SNAKE_GROUPS["target_velocity"][0]
    demos[:, lo] = 0.1
    agent = demos[:1000] + 1.0
    agent[:, lo] = 0.1

    def score(states: np.ndarray) -> np.ndarray:  # steep in the constant input, with an
        s = states.astype(float)  # interaction, so that a shift of it changes Δ
        return s[:, 0] * (1.0 + 1e3 * (s[:, lo] - 0.1))

    rows = {r.group: r for r in attribute(score, agent, demos)}
    assert rows["target_velocity"].explained == pytest.approx(0.0, abs=1e-6)
    assert rows["joint_angles"].explained == pytest.approx(1.0)
