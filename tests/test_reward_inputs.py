"""What the reward net reads of a step (``reward_net.inputs``, issue 28): the layouts,
the trajectories' steps and their files, the nets and their files, the learned reward in
RL against what training reads, and the refusals."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import merge_overrides, read_yaml
from snake_trex.envs.input_groups import SNAKE_GROUPS, input_mask
from snake_trex.envs.snake import PlanarSnakeEnv
from snake_trex.envs.tasks import make_task_env, task_shapes
from snake_trex.evaluation.attribution import attribute, occlude
from snake_trex.evaluation.probe import fixed_behaviours, probe_rows
from snake_trex.preference.approaches import build_dataset
from snake_trex.preference.prefnet import (
    PrefNet,
    PrefNetFileError,
    load_prefnet,
    predict_returns,
    predict_state_rewards,
    save_prefnet,
)
from snake_trex.preference.relabel import teacher_pairs
from snake_trex.preference.reward_inputs import (
    InputLayout,
    assemble,
    expand_groups,
    expand_mask,
    layout_of,
    trajectory_inputs,
)
from snake_trex.preference.subtrajectories import sample_subtrajectories
from snake_trex.preference.train_config import REWARD_INPUTS
from snake_trex.preference.training import fine_tune_prefnet, train_prefnet
from snake_trex.preference.trajectories import (
    INPUT_MEMBERS,
    Trajectory,
    TrajectoryFileError,
    load_trajectories,
    save_trajectories,
)
from snake_trex.rl.learned_reward import LearnedReward
from snake_trex.rl.ppo import make_vec_env
from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv
from snake_trex.rl.rollout import RolloutSettings, rollout
from snake_trex.testing.params import train_config
from snake_trex.testing.strategies import trajectories, trajectory_sets
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

runner = CliRunner()
TASKS = ("snake", "Hopper-v5")
"""The snake and a standard task (their own observation and action sizes)."""


@cache
def _sizes(task: str) -> tuple[int, int]:
    obs, action = task_shapes(task)
    return obs[0], action[0]


def _steps(task: str, n: int, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    """n random steps of ``task``: reached states, actions, previous states."""
    d, a = _sizes(task)
    return (
        rng.normal(size=(n, d)).astype(np.float32),
        rng.uniform(-1, 1, size=(n, a)).astype(np.float32),
        rng.normal(size=(n, d)).astype(np.float32),
    )


def test_the_kinds_are_the_params_values() -> None:
    assert (
        set(INPUT_MEMBERS)
        == set(REWARD_INPUTS)
        == {
            "observation",
            "observation_action",
            "transition",
        }
    )
    assert _sizes("snake") == (27, 8) and _sizes("Hopper-v5") == (11, 3)


# ------------------------------------------------------------------ layouts and shapes


@settings(max_examples=40)
@given(
    st.sampled_from(TASKS),
    st.sampled_from(REWARD_INPUTS),
    st.integers(1, 6),
    st.integers(1, 4),
    st.integers(0, 2**31 - 1),
)
def test_every_kind_has_the_shape_its_layout_says(
    task: str, inputs: str, n: int, length: int, seed: int
) -> None:
    d, a = _sizes(task)
    layout = InputLayout.of(inputs, d, a)
    size = {"observation": d, "observation_action": d + a, "transition": 2 * d}[inputs]
    assert layout.size == size
    rng = np.random.default_rng(seed)
    states, actions, previous = _steps(task, n, rng)
    x = assemble(layout, states, actions, previous)
    assert x.shape == (n, size) and x.dtype == np.float32
    # every kind reads s'; the action or the previous observation where it says so
    reached = x[:, d:] if inputs == "transition" else x[:, :d]
    np.testing.assert_array_equal(reached, states)
    if inputs == "observation_action":
        np.testing.assert_array_equal(x[:, d:], actions)
    if inputs == "transition":
        np.testing.assert_array_equal(x[:, :d], previous)
    torch.manual_seed(seed % 1000)
    net = PrefNet.for_layout(layout, hidden_dim=8)
    assert net.input_dim == size and net.layers[0].in_features == size
    assert predict_state_rewards(net, x).shape == (n,)
    snippets = torch.from_numpy(np.stack([x] * length, axis=1))  # (n, λ, F)
    assert net.returns(snippets).shape == (n,)
    # the mask of an observation column reaches that column of every observation
    mask = expand_mask(layout, [0.0] + [1.0] * (d - 1))
    assert len(mask) == size
    assert [i for i, v in enumerate(mask) if v == 0] == list(layout.observation_offsets)
    with torch.no_grad():
        net.set_input_mask(mask)
    assert net.layers[0].weight[:, list(layout.observation_offsets)].abs().sum() == 0


@pytest.mark.parametrize("task", TASKS)
def test_a_transition_net_refuses_single_states_and_an_action_net_observations(
    task: str,
) -> None:
    d, a = _sizes(task)
    states, actions, previous = _steps(task, 4, np.random.default_rng(0))
    transition = PrefNet(d, 8, "transition")
    with pytest.raises(ValueError, match=rf"'transition'.*{2 * d} values.*got \(4, {d}\)"):
        transition(torch.from_numpy(states))
    for inference in ("torch", "numpy"):
        reward = LearnedReward((transition,), inference=inference)
        with pytest.raises(ValueError, match="a transition net does not score single states"):
            reward(states, actions)
        assert reward(states, actions, previous).shape == (4,)
    with_action = PrefNet(d, 8, "observation_action", a)
    with pytest.raises(ValueError, match=rf"'observation_action'.*{d + a} values"):
        with_action(torch.from_numpy(states))
    for inference in ("torch", "numpy"):
        reward = LearnedReward((with_action,), inference=inference)
        with pytest.raises(ValueError, match="the steps' actions are missing"):
            reward(states, None, previous)
        assert reward(states, actions).shape == (4,)
    with pytest.raises(ValueError, match="same inputs"):
        LearnedReward((transition, with_action), ensemble="mean")
    with pytest.raises(ValueError, match="need an action size"):
        PrefNet(d, 8, "observation_action")
    with pytest.raises(ValueError, match="is not one of"):
        InputLayout("action", d)


@pytest.mark.parametrize("inputs", REWARD_INPUTS)
def test_the_numpy_twin_reads_every_kind_as_torch_and_keeps_the_mask(inputs: str) -> None:
    rng = np.random.default_rng(2)
    layout = InputLayout.of(inputs, 27, 8)
    torch.manual_seed(1)
    net = PrefNet.for_layout(layout)
    net.set_input_normalization(rng.normal(2.0, 3.0, size=(60, layout.size)))
    net.set_input_mask(expand_mask(layout, input_mask(["heading"])))
    states, actions, previous = _steps("snake", 16, rng)
    torch_r, numpy_r = LearnedReward((net,)), LearnedReward((net,), inference="numpy")
    expected = torch_r(states, actions, previous)
    np.testing.assert_allclose(numpy_r(states, actions, previous), expected, rtol=1e-5, atol=1e-5)
    # the heading (column 16) is masked in every observation the net reads
    moved_s, moved_p = states.copy(), previous.copy()
    moved_s[:, 16] += 100.0
    moved_p[:, 16] -= 100.0
    for reward in (torch_r, numpy_r):
        np.testing.assert_array_equal(
            reward(moved_s, actions, moved_p), reward(states, actions, previous)
        )
    # the action is never masked: a net reading it sees it
    if inputs == "observation_action":
        assert not np.allclose(torch_r(states, -actions, previous), expected)


# ------------------------------------------------------------------ trajectories' steps


@settings(max_examples=30)
@given(trajectories(min_length=2, max_length=15, action_dim=3))
def test_a_steps_previous_state_is_the_last_one_or_its_episodes_start(traj) -> None:  # type: ignore[no-untyped-def]
    previous = traj.previous_states
    starts = np.flatnonzero(traj.episode_start)
    np.testing.assert_array_equal(previous[starts], traj.start_states)
    for k in range(1, traj.length):
        if not traj.episode_start[k]:
            np.testing.assert_array_equal(previous[k], traj.states[k - 1])
    assert traj.episode_start[1:][traj.terminated[:-1]].all()  # a fall restarts
    for inputs in REWARD_INPUTS:
        layout = layout_of([traj], inputs)
        assert trajectory_inputs(traj, layout).shape == (traj.length, layout.size)


def test_trajectories_refuse_inconsistent_steps() -> None:
    good = make_trajectories(SyntheticConfig(2, 6, action_dim=2), np.random.default_rng(0))[0]
    fields = {
        "states": good.states,
        "distance": good.distance,
        "reward": good.reward,
        "power_reward": good.power_reward,
        "timestep": 0,
    }
    steps = {"actions": good.actions, "episode_start": good.episode_start}
    with pytest.raises(ValueError, match="give all three or none"):
        Trajectory(**fields, **steps)
    cases = [
        ({"episode_start": np.zeros(6, bool)}, "first step True"),
        ({"actions": np.zeros((5, 2))}, r"actions must have shape \(6, A\)"),
        ({"start_states": np.zeros((2, 27))}, r"start_states must have shape \(1, 27\)"),
        ({"actions": np.full((6, 2), np.nan)}, "actions contains non-finite"),
    ]
    for change, message in cases:
        values = {**steps, "start_states": good.start_states, **change}
        with pytest.raises(ValueError, match=message):
            Trajectory(**fields, **values)
    terminated = np.zeros(6, bool)
    terminated[2] = True  # a fall not followed by an episode start
    with pytest.raises(ValueError, match="after a terminated one"):
        Trajectory(**fields, terminated=terminated, **steps, start_states=good.start_states)


@settings(
    max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(trajectory_sets(max_size=4, action_dim=2))
def test_steps_round_trip_as_format_4(tmp_path: Path, trajs: list) -> None:  # type: ignore[type-arg]
    path = tmp_path / "steps.npz"
    save_trajectories(path, trajs)
    with np.load(path) as archive:
        assert int(archive["format_version"]) == 4 and "noise" not in archive.files
    for inputs in REWARD_INPUTS:
        loaded = load_trajectories(path, "snake", inputs)
        for a, b in zip(sorted(trajs, key=lambda t: t.timestep), loaded, strict=True):
            np.testing.assert_array_equal(a.actions, b.actions)
            np.testing.assert_array_equal(a.episode_start, b.episode_start)
            np.testing.assert_array_equal(a.start_states, b.start_states)
            np.testing.assert_array_equal(a.previous_states, b.previous_states)


def test_noise_levels_with_steps_and_files_without_them(tmp_path: Path) -> None:
    import dataclasses

    rng = np.random.default_rng(0)
    with_steps = make_trajectories(SyntheticConfig(3, 8, action_dim=2), rng)
    noisy = [dataclasses.replace(t, noise=0.1 * i) for i, t in enumerate(with_steps)]
    save_trajectories(tmp_path / "noisy.npz", noisy)
    loaded = load_trajectories(tmp_path / "noisy.npz", inputs="observation_action")
    assert [t.noise for t in loaded] == [0.0, 0.1, 0.2] and all(t.has_steps for t in loaded)
    # files of trajectories without steps are written as before (formats 2 and 3)
    old = make_trajectories(SyntheticConfig(3, 8), rng)
    old_noisy = [dataclasses.replace(t, noise=0.5) for t in old]
    for name, trajs, version in (("old.npz", old, 2), ("old_noise.npz", old_noisy, 3)):
        save_trajectories(tmp_path / name, trajs)
        with np.load(tmp_path / name) as archive:
            assert int(archive["format_version"]) == version
            assert not {"actions", "episode_start", "start_states"} & set(archive.files)
        assert len(load_trajectories(tmp_path / name)) == 3  # the thesis' net needs no steps
        for inputs in ("observation_action", "transition"):
            member = INPUT_MEMBERS[inputs][0]
            with pytest.raises(
                TrajectoryFileError,
                match=rf"{name}: no array '{member}', which reward_net.inputs '{inputs}' needs",
            ):
                load_trajectories(tmp_path / name, "snake", inputs)
    with pytest.raises(ValueError, match="every trajectory has its steps"):
        save_trajectories(tmp_path / "mixed.npz", [old[0], with_steps[1]])


def _step_arrays(tmp_path: Path) -> dict[str, np.ndarray]:
    trajs = make_trajectories(SyntheticConfig(2, 6, action_dim=2), np.random.default_rng(1))
    save_trajectories(tmp_path / "good.npz", trajs)
    with np.load(tmp_path / "good.npz") as archive:
        return {k: archive[k] for k in archive.files}


def _set(name: str, index: tuple, value: object):  # type: ignore[no-untyped-def]
    def change(arrays: dict) -> None:  # type: ignore[type-arg]
        arrays[name][index] = value

    return change


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda a: a.pop("actions"), r"format 4 needs array\(s\) \['actions'\]"),
        (lambda a: a.update(actions=a["actions"].astype(np.float64)), "actions must be float32"),
        (lambda a: a.update(actions=a["actions"][:, :3]), r"actions must have shape \(2, 6\)"),
        (_set("episode_start", (1, 0), False), "each trajectory's first step begins one"),
        (_set("terminated", (0, 2), True), "after a terminated one must begin an episode"),
        (lambda a: a.update(start_states=a["start_states"][:1]), r"one per episode start"),
        (_set("start_states", (0, 0), np.inf), "start_states contains non-finite"),
        (lambda a: a.update(format_version=np.array(2)), "format 2 has no arrays"),
    ],
)
def test_load_refuses_bad_step_members(tmp_path: Path, mutate, message: str) -> None:  # type: ignore[no-untyped-def]
    arrays = _step_arrays(tmp_path)
    mutate(arrays)
    path = tmp_path / "bad.npz"
    np.savez_compressed(path, **arrays)
    with pytest.raises(TrajectoryFileError, match=rf"bad\.npz: .*{message}"):
        load_trajectories(path)


class _Replay:
    """An actor that plays a fixed sequence of actions, one per call."""

    def __init__(self, actions: np.ndarray) -> None:
        self.actions, self.k = actions, 0

    def act(self, observation: np.ndarray, rng: np.random.Generator | None) -> np.ndarray:
        self.k += 1
        return self.actions[self.k - 1]


HOPPER_STEPS = 160


def _hopper_actions() -> np.ndarray:
    """Uniform actions that make a Hopper fall a few times in HOPPER_STEPS steps."""
    return np.random.default_rng(1).uniform(-1, 1, size=(HOPPER_STEPS, 3)).astype(np.float32)


def _hopper_rollout(actions: np.ndarray):  # type: ignore[no-untyped-def]
    settings = RolloutSettings(HOPPER_STEPS, target_velocity=None, deterministic=True)
    return rollout(_Replay(actions), make_task_env("Hopper-v5"), settings, 0, seed=3)


def test_rollouts_record_their_steps_across_resets() -> None:
    actions = _hopper_actions()
    traj = _hopper_rollout(actions)
    assert traj.has_steps and traj.n_terminations >= 2  # the steps cross resets
    np.testing.assert_array_equal(traj.actions, actions)
    assert traj.episode_start.sum() == traj.n_terminations + 1
    first, _ = make_task_env("Hopper-v5").reset(seed=3)
    np.testing.assert_array_equal(traj.start_states[0], first.astype(np.float32))
    # the probe's hand-made behaviours of the snake have their steps too
    behaviours = fixed_behaviours(PlanarSnakeEnv(episode_length=12), 12, 0.1, 0.37, seed=0)
    assert all(t.has_steps and t.start_states.shape == (1, 27) for t in behaviours.values())
    zero = behaviours["zero_action"]
    assert not zero.actions.any() and zero.previous_states[1:].tolist() == zero.states[:-1].tolist()


# ------------------------------------------------------------------ RL reads as training


@pytest.mark.parametrize("inputs", REWARD_INPUTS)
def test_the_wrapper_scores_each_step_as_training_reads_it(inputs: str) -> None:
    """The vectorised environment's r̂ of every step (resets included) is the net's r̂ of
    the same steps recorded by a roll-out, as the training tuples read them."""
    d, a = _sizes("Hopper-v5")
    torch.manual_seed(0)
    net = PrefNet.for_layout(InputLayout.of(inputs, d, a), hidden_dim=16)
    actions = _hopper_actions()
    venv = LearnedRewardVecEnv(make_vec_env(1, {"task": "Hopper-v5"}), net)
    venv.seed(3)
    venv.reset()
    got = np.array([venv.step(actions[k][None])[1][0] for k in range(HOPPER_STEPS)])
    traj = _hopper_rollout(actions)
    expected = predict_state_rewards(net, trajectory_inputs(traj, net.layout))
    np.testing.assert_allclose(got, expected, rtol=1e-5, atol=1e-6)
    if inputs != "observation":  # the inputs do change what is scored
        plain = PrefNet(d, 16)
        plain.layers[2:].load_state_dict(net.layers[2:].state_dict())
        assert not np.allclose(expected, predict_state_rewards(plain, traj.states), atol=1e-3)
    with pytest.raises(ValueError, match="environments' observations have shape"):
        LearnedRewardVecEnv(make_vec_env(1, {"episode_length": 5}), net)  # a snake's


# ------------------------------------------------------------------ training data and nets


def test_every_kind_cuts_the_same_steps_and_trains_its_own_net() -> None:
    trajs = make_trajectories(SyntheticConfig(4, 30, action_dim=8), np.random.default_rng(0))
    pools = {
        k: sample_subtrajectories(trajs, 5, 6, np.random.default_rng(7), inputs=k)
        for k in REWARD_INPUTS
    }
    obs = pools["observation"]
    assert obs.states.shape == (20, 6, 27)
    index = obs.start[:, None] + np.arange(6)
    actions = np.stack([trajs[i].actions for i in obs.trajectory_index])
    previous = np.stack([trajs[i].previous_states for i in obs.trajectory_index])
    rows = np.arange(20)[:, None]
    for k, pool in pools.items():
        np.testing.assert_array_equal(pool.start, obs.start)
        assert pool.layout == layout_of(trajs, k) and pool.states.shape[-1] == pool.layout.size
    np.testing.assert_array_equal(pools["observation_action"].states[..., :27], obs.states)
    np.testing.assert_array_equal(
        pools["observation_action"].states[..., 27:], actions[rows, index]
    )
    np.testing.assert_array_equal(pools["transition"].states[..., 27:], obs.states)
    np.testing.assert_array_equal(pools["transition"].states[..., :27], previous[rows, index])
    dataset = build_dataset(trajs, "pair", 5, 6, np.random.default_rng(3), inputs="transition")
    assert dataset.layout.inputs == "transition" and dataset.states.shape[1:] == (2, 6, 54)
    config = train_config(epochs=1, inputs="transition", masked_inputs=["heading"])
    net, _ = train_prefnet(dataset, config)
    assert net.layout == dataset.layout
    first = net.layers[0].weight.detach()
    assert first[:, [16, 27 + 16]].abs().sum() == 0 and first[:, [15, 42]].abs().sum() > 0
    with pytest.raises(ValueError, match=r"reward_net.inputs is 'observation', but the tuples"):
        train_prefnet(dataset, train_config(epochs=1))
    observation = build_dataset(trajs, "pair", 5, 6, np.random.default_rng(3))
    with pytest.raises(ValueError, match=r"reward_net.inputs is 'transition'"):
        fine_tune_prefnet(net, observation, config, 1, 0)
    without_steps = make_trajectories(SyntheticConfig(2, 30), np.random.default_rng(1))
    with pytest.raises(ValueError, match="has no actions"):
        sample_subtrajectories(without_steps, 5, 6, np.random.default_rng(0), "observation_action")


def test_teacher_pairs_hold_the_nets_inputs() -> None:
    config = SyntheticConfig(3, 20, action_dim=8)
    agent = make_trajectories(config, np.random.default_rng(0))
    demos = make_trajectories(config, np.random.default_rng(1))
    pairs, _ = teacher_pairs(agent, demos, 6, 5, np.random.default_rng(2), inputs="transition")
    assert pairs.states.shape == (6, 2, 5, 54) and pairs.layout.inputs == "transition"
    plain, _ = teacher_pairs(agent, demos, 6, 5, np.random.default_rng(2))
    np.testing.assert_array_equal(plain.states, pairs.states[..., 27:])  # the same snippets
    old = make_trajectories(SyntheticConfig(3, 20), np.random.default_rng(1))
    with pytest.raises(ValueError, match="has no episode_start, start_states"):
        teacher_pairs(agent, old, 6, 5, np.random.default_rng(2), inputs="transition")


@pytest.mark.parametrize("inputs", REWARD_INPUTS)
def test_the_net_file_keeps_its_inputs(tmp_path: Path, inputs: str) -> None:
    layout = InputLayout.of(inputs, 11, 3)
    torch.manual_seed(0)
    net = PrefNet.for_layout(layout, hidden_dim=8)
    path = tmp_path / "net.pt"
    save_prefnet(path, net)
    assert load_prefnet(path, hidden_dim=8).layout == layout
    loaded = load_prefnet(path, obs_dim=11, hidden_dim=8, inputs=inputs, action_dim=3)
    x = np.random.default_rng(0).normal(size=(5, layout.size)).astype(np.float32)
    np.testing.assert_array_equal(predict_state_rewards(loaded, x), predict_state_rewards(net, x))
    for other in REWARD_INPUTS:
        if other != inputs:
            with pytest.raises(
                PrefNetFileError,
                match=rf"net\.pt: a reward net trained on reward_net.inputs '{inputs}', but "
                rf"the reward here reads '{other}'",
            ):
                load_prefnet(path, hidden_dim=8, inputs=other)
    if inputs == "observation_action":
        with pytest.raises(PrefNetFileError, match=r"actions of size 3, but the task's .* 6"):
            load_prefnet(path, hidden_dim=8, action_dim=6)


def test_old_net_files_load_as_observation_and_bad_layouts_are_refused(tmp_path: Path) -> None:
    state = PrefNet().state_dict()
    old = {k: v for k, v in state.items() if k != "input_layout"}
    torch.save(old, tmp_path / "old.pt")
    assert load_prefnet(tmp_path / "old.pt").inputs == "observation"
    with pytest.raises(PrefNetFileError, match=r"old\.pt: a reward net trained on .*'observation'"):
        load_prefnet(tmp_path / "old.pt", inputs="transition")
    cases = [
        (torch.tensor([7, 27, 0]), "input_layout must be int64"),
        (torch.tensor([0.0, 27.0, 0.0]), "input_layout must be int64"),
        (torch.tensor([2, 27, 0]), "first layer reads 27 values"),
        (torch.tensor([1, 27, 0]), "input_layout: .*need an action size >= 1"),
    ]
    for layout, message in cases:
        torch.save({**old, "input_layout": layout}, tmp_path / "bad.pt")
        with pytest.raises(PrefNetFileError, match=rf"bad\.pt: .*{message}"):
            load_prefnet(tmp_path / "bad.pt")


def test_the_probe_and_the_attribution_read_the_nets_own_inputs() -> None:
    layout = InputLayout.of("observation_action", 27, 8)
    torch.manual_seed(0)
    net = PrefNet.for_layout(layout, hidden_dim=16)
    net.set_input_mask([0.0] * 27 + [1.0] * 8)  # r̂ of the action alone
    groups = expand_groups(layout, SNAKE_GROUPS)
    assert groups["action"] == ((27, 35),) and groups["heading"] == ((16, 17),)
    rng = np.random.default_rng(0)
    demos = rng.normal(size=(50, 35)).astype(np.float32)
    states = (2.0 * rng.normal(size=(30, 35))).astype(np.float32)
    rows = {
        r.group: r
        for r in attribute(lambda s: predict_state_rewards(net, s), states, demos, groups)
    }
    assert rows["action"].share == pytest.approx(1.0)
    assert all(rows[g].share == 0.0 for g in SNAKE_GROUPS)
    pair = expand_groups(InputLayout.of("transition", 27), SNAKE_GROUPS)
    assert pair["heading"] == ((16, 17), (43, 44)) and "action" not in pair
    steps = rng.normal(size=(5, 54)).astype(np.float32)
    changed = np.flatnonzero((occlude(steps, pair["heading"], np.zeros(54)) != steps).any(axis=0))
    assert changed.tolist() == [16, 43]
    behaviours = fixed_behaviours(PlanarSnakeEnv(episode_length=12), 12, 0.1, 0.37, seed=0)
    scorer = {"n": lambda trajs: predict_returns(net, trajs)}
    probe = probe_rows(scorer, {k: [v] for k, v in behaviours.items()})
    zero = next(r for r in probe if r.behaviour == "zero_action")
    actions = trajectory_inputs(behaviours["zero_action"], layout)
    assert zero.g_hat == pytest.approx(float(predict_state_rewards(net, actions).sum()), rel=1e-5)


# ------------------------------------------------------------------ the commands refuse


def _params(tmp_path: Path, inputs: str) -> Path:
    data = merge_overrides(read_yaml(ROOT / "params.yaml"), read_yaml(ROOT / "params/smoke.yaml"))
    path = tmp_path / f"{inputs}.yaml"
    path.write_text(yaml.safe_dump(merge_overrides(data, {"reward_net": {"inputs": inputs}})))
    return path


def test_the_commands_refuse_nets_and_files_of_other_inputs(tmp_path: Path) -> None:
    nets = tmp_path / "nets"
    save_prefnet(nets / "pair_0.pt", PrefNet())  # the thesis' net, of observations
    params = _params(tmp_path, "transition")
    result = runner.invoke(
        app,
        [
            *("train-policy", "--params", str(params), "--approach", "pair", "--agent", "0"),
            *("--reward-dir", str(nets), "--out", str(tmp_path / "agents"), "--no-progress"),
        ],
    )
    cli_one_line_exit_2(result, "pair_0.pt", "'observation'", "'transition'", prefix="error: ")
    assert not (tmp_path / "agents").exists()
    demos = tmp_path / "demos.npz"  # rolled out before the steps were stored: format 2
    save_trajectories(demos, make_trajectories(SyntheticConfig(15, 25), np.random.default_rng(0)))
    out = tmp_path / "net.pt"
    result = runner.invoke(
        app,
        [
            *("train-reward", "--params", str(_params(tmp_path, "observation_action"))),
            *("--approach", "pair", "--seed", "0", "--demonstrations", str(demos)),
            *("--out", str(out), "--metrics", str(tmp_path / "m.json"), "--no-progress"),
        ],
    )
    cli_one_line_exit_2(result, "demos.npz", "'actions'", "reward_net.inputs", prefix="error: ")
    assert not out.exists()
    ranking = [
        *("evaluate-ranking", "--params", str(_params(tmp_path, "observation"))),
        *("--demonstrations", str(demos), "--reward-dir", str(nets)),
        *("--out", str(tmp_path / "ranking.json")),
    ]
    result = runner.invoke(app, ranking)
    cli_one_line_exit_2(result, ".pt", prefix="error: ")  # the smoke params' other nets are missing
    assert not (tmp_path / "ranking.json").exists()
    for approach in ("pair", "triplet", "naive_triplet"):
        save_prefnet(nets / f"{approach}_0.pt", PrefNet(inputs="transition"))
    result = runner.invoke(app, ranking)
    cli_one_line_exit_2(result, "pair_0.pt", "'transition'", "'observation'", prefix="error: ")


@pytest.mark.parametrize("inputs", REWARD_INPUTS)
def test_params_take_every_kind_with_a_mask_of_the_snakes_groups(inputs: str) -> None:
    from snake_trex.config import parse_params

    data = read_yaml(ROOT / "params.yaml")
    assert parse_params(data).reward_net.inputs == "observation"  # the thesis, the default
    masked = {"reward_net": {"inputs": inputs, "masked_inputs": ["heading"]}}
    r = parse_params(merge_overrides(data, masked)).reward_net
    assert r.train_config().inputs == inputs and r.masked_inputs == ("heading",)
