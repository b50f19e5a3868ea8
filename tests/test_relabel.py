"""Relabelling by a scripted teacher (issue 20 (h)): the teacher's labels, the fine-tuning
and the rounds during an agent's training."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch
from hypothesis import given
from hypothesis import strategies as st

from conftest import cli_one_line_exit_2
from snake_trex.config import ConfigError, parse_params
from snake_trex.preference.approaches import build_dataset
from snake_trex.preference.prefnet import PrefNet
from snake_trex.preference.relabel import (
    agent_preferred_share,
    is_agent,
    teacher_labels,
    teacher_pairs,
)
from snake_trex.preference.training import fine_tune_prefnet, train_prefnet
from snake_trex.rl.learned_reward import LearnedReward
from snake_trex.rl.policy import train_policy
from snake_trex.rl.relabel import RelabelCallback, RelabelSettings, teacher_agreement
from snake_trex.rl.rollout import RolloutSettings
from snake_trex.testing.params import PARAMS_PATH, paper_params, ppo_config, train_config
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

SUB_LEN = 10
FEW = SyntheticConfig(n_trajectories=12, length=100, timestep_spacing=1000, warmup=10)


def _trajectories(seed: int, n: int = 12):
    return make_trajectories(replace(FEW, n_trajectories=n), np.random.default_rng(seed))


@given(st.lists(st.tuples(st.floats(-50, 50), st.floats(-50, 50)), min_size=1, max_size=20))
def test_teacher_labels_are_one_hot_on_the_higher_true_return(pairs) -> None:
    returns = np.array(pairs)
    if np.any(returns[:, 0] == returns[:, 1]):
        with pytest.raises(ValueError, match="equal returns"):
            teacher_labels(returns)
        return
    labels = teacher_labels(returns)
    assert labels.dtype == np.float32 and (labels.sum(axis=1) == 1).all()
    assert (returns[labels == 1] > returns[labels == 0]).all()


def test_teacher_pairs_put_one_agent_snippet_against_one_demonstration() -> None:
    agent, demos = _trajectories(1, 2), _trajectories(2)
    dataset, returns = teacher_pairs(agent, demos, 200, SUB_LEN, np.random.default_rng(0))
    assert dataset.states.shape == (200, 2, SUB_LEN, 27) and len(dataset) == 200
    agent_member = is_agent(dataset)
    assert (agent_member.sum(axis=1) == 1).all()  # one agent snippet, one demonstration's
    assert 0 < agent_member[:, 0].mean() < 1  # the agent's member in both places
    assert sorted(dataset.members.ravel()) == list(range(400))  # the round's pool of snippets
    # every member's return is the sum of its source's true rewards over its λ steps
    for i in range(0, 200, 17):
        for j in range(2):
            pool = agent if agent_member[i, j] else demos
            start = dataset.starts[i, j]
            source = next(t for t in pool if t.timestep == dataset.total_timesteps[i, j] - start)
            assert np.array_equal(dataset.states[i, j], source.states[start : start + SUB_LEN])
            assert returns[i, j] == pytest.approx(source.reward[start : start + SUB_LEN].sum())
    assert (returns[dataset.labels == 1] > returns[dataset.labels == 0]).all()
    share = agent_preferred_share(dataset)
    assert share == pytest.approx(dataset.labels[agent_member].mean())
    again, _ = teacher_pairs(agent, demos, 200, SUB_LEN, np.random.default_rng(0))
    assert np.array_equal(again.states, dataset.states)
    assert np.array_equal(again.labels, dataset.labels)


def test_fine_tuning_moves_the_net_towards_the_teacher_and_is_seeded() -> None:
    demos = _trajectories(4)
    config = train_config(epochs=1, batch_size=16, lr=1e-3)
    offline = build_dataset(demos, "pair", n_sub=10, sub_len=SUB_LEN, rng=np.random.default_rng(0))
    net, _ = train_prefnet(offline, config, seed=0)
    # a teacher whose true reward is flipped contradicts the offline ranking
    flipped = [replace(t, reward=-t.reward) for t in demos]
    pairs, _ = teacher_pairs(flipped[:3], flipped[-3:], 300, SUB_LEN, np.random.default_rng(1))

    def agreement(n: PrefNet) -> float:
        with torch.no_grad():
            g = n.returns(torch.from_numpy(pairs.states))
        return float(((g[:, 0] > g[:, 1]).numpy() == (pairs.labels[:, 0] == 1)).mean())

    before = agreement(net)
    tuned = [PrefNet(), PrefNet()]
    for copy in tuned:
        copy.load_state_dict(net.state_dict())
        fine_tune_prefnet(copy, pairs, config.model_copy(update={"lr": 1e-3}), epochs=5, seed=3)
    assert agreement(tuned[0]) > before + 0.2
    assert all(torch.equal(v, tuned[1].state_dict()[k]) for k, v in tuned[0].state_dict().items())
    with pytest.raises(ValueError, match="epochs"):
        fine_tune_prefnet(tuned[0], pairs, config, epochs=0, seed=0)


def test_learned_reward_refresh_takes_up_new_weights_in_numpy_inference() -> None:
    torch.manual_seed(0)
    net = PrefNet()
    reward = LearnedReward((net,), inference="numpy")
    states = np.random.default_rng(0).standard_normal((5, 27)).astype(np.float32)
    before = reward(states, None)
    with torch.no_grad():
        net.layers[-1].bias += 1.0
    assert np.array_equal(reward(states, None), before)  # the numpy copy is stale ...
    reward.refresh()
    assert np.allclose(reward(states, None), before + 1.0, atol=1e-5)  # ... until refreshed
    assert not any(p.requires_grad for p in net.parameters())


def test_teacher_agreement_from_the_round_outputs_is_the_nets_pair_accuracy() -> None:
    agent, demos = _trajectories(1, 2), _trajectories(2)
    pairs, _ = teacher_pairs(agent, demos, 50, SUB_LEN, np.random.default_rng(0))
    torch.manual_seed(0)
    net = PrefNet()
    outputs = (
        LearnedReward((net,), inference="numpy")
        .net_outputs(pairs.states.reshape(-1, 27))
        .reshape(1, 50, 2, SUB_LEN)
    )
    with torch.no_grad():
        g_hat = net.returns(torch.from_numpy(pairs.states))
    expected = float((g_hat.argmax(dim=1).numpy() == pairs.labels.argmax(axis=1)).mean())
    assert 0.0 < expected < 1.0  # an untrained net: the test can tell
    assert teacher_agreement(outputs[0].sum(-1), pairs.labels) == pytest.approx(expected)


def test_relabel_params_are_validated_against_the_rest() -> None:
    data = paper_params().model_dump()
    data["relabel"] = {**data["relabel"], "rounds": 5}
    parse_params(data)
    bounded = {**data, "policy": {**data["policy"], "reward_bound": "demonstrations"}}
    with pytest.raises(ConfigError, match=r"relabel\.rounds"):
        parse_params(bounded)
    too_many = {**data, "relabel": {**data["relabel"], "rounds": 10_000}}
    with pytest.raises(ConfigError, match="PPO batches"):
        parse_params(too_many)
    with pytest.raises(ConfigError, match=r"relabel\.pairs_per_round"):
        parse_params({**data, "relabel": {**data["relabel"], "pairs_per_round": 0}})
    assert parse_params(data).relabel.label_budget == 5 * data["relabel"]["pairs_per_round"]
    # snippets of a whole roll-out leave no start to draw (section 4.1: Λ >= λ + 1), with
    # or without relabelling
    steps = data["rollout"]["steps"]
    for rounds in (0, 5):
        whole = {**data, "data": {**data["data"], "sub_len": steps}}
        whole["relabel"] = {**data["relabel"], "rounds": rounds}
        with pytest.raises(ConfigError, match=r"data\.sub_len = \d+ must be shorter"):
            parse_params(whole)


def _relabelled_agent(tmp_path: Path, name: str) -> tuple[RelabelCallback, PrefNet]:
    demos = _trajectories(5)
    config = train_config(epochs=1, batch_size=32)
    offline = build_dataset(demos, "pair", n_sub=10, sub_len=SUB_LEN, rng=np.random.default_rng(0))
    net, _ = train_prefnet(offline, config, seed=0)
    original = PrefNet()
    original.load_state_dict(net.state_dict())
    reward = LearnedReward((net,), inference="numpy")
    ppo = ppo_config(total_timesteps=2048, n_steps_total=512, n_envs=4, n_epochs=1, batch_size=256)
    settings = RelabelSettings(rounds=2, pairs_per_round=20, episodes_per_round=1, epochs=1, seed=7)
    callback = RelabelCallback(
        reward,
        [offline],
        demos,
        settings,
        config,
        SUB_LEN,
        RolloutSettings(steps=100, target_velocity=0.1, seed=0),
        total_timesteps=2048,
        env_kwargs={"episode_length": 100},
    )
    train_policy(
        reward,
        ppo,
        seed=0,
        out_dir=tmp_path / name,
        target_velocity=0.1,
        env_kwargs={"episode_length": 100},
        callbacks=[callback],
    )
    return callback, original


def test_relabel_rounds_run_during_training_and_are_reproducible(tmp_path: Path) -> None:
    callback, original = _relabelled_agent(tmp_path, "a")
    records = callback.records
    # 2048 steps in batches of 512: boundaries 682 and 1365, reached after batches 2 and 3
    assert [r["timestep"] for r in records] == [1024, 1536]
    assert [r["labels_total"] for r in records] == [20, 40]
    for r in records:
        assert 0 <= r["agent_preferred_share"] <= 1
        assert len(r["teacher_agreement_before"]) == len(r["learned_advantage_before"]) == 1
    net = callback.reward.nets[0]
    assert any(not torch.equal(v, original.state_dict()[k]) for k, v in net.state_dict().items())
    again, _ = _relabelled_agent(tmp_path, "b")
    assert again.records == records
    assert all(
        torch.equal(v, again.reward.nets[0].state_dict()[k]) for k, v in net.state_dict().items()
    )
    with pytest.raises(ValueError, match="one dataset per net"):
        RelabelCallback(
            callback.reward,
            [],
            callback.demonstrations,
            callback.settings,
            callback.train_config,
            SUB_LEN,
            RolloutSettings(steps=100),
            2048,
        )


def test_train_policy_refuses_relabelling_an_approach_of_triplets(tmp_path: Path) -> None:
    import yaml
    from typer.testing import CliRunner

    from snake_trex.cli import app
    from snake_trex.preference.prefnet import save_prefnet

    data = yaml.safe_load(PARAMS_PATH.read_text())
    data["relabel"]["rounds"] = 1
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump(data))
    nets = tmp_path / "nets"
    save_prefnet(nets / "triplet_0.pt", PrefNet())
    args = ["train-policy", "--params", str(params), "--approach", "triplet", "--agent", "0"]
    out = tmp_path / "policy"
    result = CliRunner().invoke(app, [*args, "--reward-dir", str(nets), "--out", str(out)])
    cli_one_line_exit_2(result, "relabel.rounds", "3-tuples")
    assert not out.exists()
