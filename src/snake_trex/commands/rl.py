"""RL stage commands: demonstrator, roll-outs, PPO on the learned reward, evaluation."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from snake_trex.commands._common import (
    DEMOS_OPTION,
    PARAMS_OPTION,
    fail,
    read_json,
    setup_logging,
    write_json,
)

CURVE_NAME = "curve.tsv"
"""The learning curve's file name in an agent's directory."""


def _publish_curve(source: Path, target: Path) -> None:
    """Copy a run's learning curve to its committed place, or exit 2 naming the file."""
    from snake_trex.io import atomic_write_text

    if not source.is_file():
        raise fail(f"{source}: the run has no learning curve")
    atomic_write_text(target, source.read_text())


def _checkpoints(directory: Path):  # type: ignore[no-untyped-def]
    """The checkpoints in ``directory``, or exit 2 naming the directory."""
    from snake_trex.rl.checkpoints import list_checkpoints

    try:
        ckpts = list_checkpoints(directory)
    except FileNotFoundError as err:
        raise fail(str(err)) from None
    if not ckpts:
        raise fail(f"{directory}: no checkpoints found")
    return ckpts


def _rollout_settings(p, seed: int | None):  # type: ignore[no-untyped-def]
    """``rollout`` parameters as :class:`RolloutSettings`, with an optional seed override."""
    from snake_trex.rl.rollout import RolloutSettings

    r = p.rollout
    return RolloutSettings(
        steps=r.steps,
        target_velocity=r.target_velocity,
        deterministic=r.deterministic,
        seed=r.seed if seed is None else seed,
    )


def demonstrate(
    params: Path = PARAMS_OPTION,
    out: Path = typer.Option(Path("data/checkpoints"), help="Checkpoint directory."),
    seed: int | None = typer.Option(None, min=0, max=2**32 - 1, help="Override demonstrator.seed."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Train the PPO demonstrator on the ground-truth reward (section 4.1, table A.1)."""
    from snake_trex.commands._envs import task_envs_or_exit
    from snake_trex.commands._params import load_params_or_exit

    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.envs.curriculum import TargetVelocityCurriculum
    from snake_trex.rl.demonstrator import train_demonstrator
    from snake_trex.rl.ppo_config import PPOConfig

    d = p.demonstrator
    ppo = PPOConfig.from_section(d)
    curriculum = (
        None if d.curriculum is None else TargetVelocityCurriculum(**d.curriculum.model_dump())
    )
    with task_envs_or_exit():
        result = train_demonstrator(
            out,
            ppo,
            seed=d.seed if seed is None else seed,
            checkpoint_every=d.checkpoint_every,
            curriculum=curriculum,
            env_kwargs=p.env.kwargs(),
            progress=progress,
        )
    typer.echo(f"{len(result.checkpoints)} checkpoints in {out} ({result.wall_time_s:.0f} s)")


def rollout(
    params: Path = PARAMS_OPTION,
    checkpoints: Path = typer.Option(Path("data/checkpoints"), help="Checkpoint directory."),
    out: Path = typer.Option(Path("data/demonstrations.npz"), help="Trajectory file."),
    summary: Path | None = typer.Option(None, help="Write per-trajectory totals as JSON."),
    curve: Path | None = typer.Option(None, help="Publish the demonstrator's learning curve."),
    seed: int | None = typer.Option(None, min=0, max=2**32 - 1, help="Override rollout.seed."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Roll every checkpoint out for one Λ-step episode (section 4.1, steps 2-4)."""
    from snake_trex.commands._envs import task_envs_or_exit
    from snake_trex.commands._metrics import write_metrics
    from snake_trex.commands._params import load_params_or_exit

    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.preference.trajectories import save_trajectories
    from snake_trex.rl.checkpoints import CheckpointFileError
    from snake_trex.rl.rollout import rollout_checkpoints

    ckpts = _checkpoints(checkpoints)
    if curve is not None and not (checkpoints / CURVE_NAME).is_file():
        raise fail(f"{checkpoints / CURVE_NAME}: the demonstrator has no learning curve")
    settings = _rollout_settings(p, seed)
    start = time.perf_counter()
    try:
        with task_envs_or_exit():
            trajectories = rollout_checkpoints(
                ckpts, settings, p.env.kwargs(), progress=progress, workers=p.rollout.workers
            )
    except CheckpointFileError as err:
        raise fail(str(err)) from None
    save_trajectories(out, trajectories, task=p.env.task)
    if summary is not None:
        write_metrics(summary, _totals(p, trajectories), params, "rollout", start)
    if curve is not None:
        _publish_curve(checkpoints / CURVE_NAME, curve)
    typer.echo(f"{len(trajectories)} trajectories -> {out} ({time.perf_counter() - start:.0f} s)")


def _totals(p, trajectories) -> dict[str, list]:  # type: ignore[no-untyped-def]
    """Per-trajectory timesteps, distances, returns and the task's own measures."""
    totals: dict[str, list] = {
        "timestep": [t.timestep for t in trajectories],
        "distance": [t.cumulative_distance for t in trajectories],
        "return": [t.cumulative_reward for t in trajectories],
    }
    if p.env.is_snake:
        totals["power_reward"] = [t.cumulative_power_reward for t in trajectories]
    else:  # a task whose episodes can end early (the snake's never do)
        totals["episode_steps"] = [t.episode_length for t in trajectories]
        totals["terminations"] = [t.n_terminations for t in trajectories]
    return totals


def rollout_noise(
    params: Path = PARAMS_OPTION,
    checkpoints: Path = typer.Option(
        Path("data/checkpoints"), help="Checkpoint directory; its last checkpoint acts."
    ),
    out: Path = typer.Option(
        Path("data/noise_demonstrations.npz"), help="Trajectory file with noise levels."
    ),
    summary: Path | None = typer.Option(
        None, help="Write the checkpoint and per-trajectory noise and totals as JSON."
    ),
    progress: bool = typer.Option(True, help="Show a progress bar."),
    last_training: bool = typer.Option(
        False,
        "--last-training",
        help="Act with the last training checkpoint (the data.n_train-th by timestep), "
        "not the last one.",
    ),
) -> None:
    """D-REX's noise roll-outs (beyond the thesis): the last checkpoint, ε-greedy.

    For every ε of noise_rollout.levels, noise_rollout.episodes_per_level roll-outs of
    rollout.steps steps at rollout.target_velocity; at each step a uniformly random
    action replaces the policy's with probability ε. The file's timesteps are the
    roll-outs' running index (docs/preference.md, "D-REX").
    """
    from snake_trex.commands._envs import task_envs_or_exit
    from snake_trex.commands._metrics import write_metrics
    from snake_trex.commands._params import load_params_or_exit

    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.preference.trajectories import save_trajectories
    from snake_trex.rl.checkpoints import CheckpointFileError
    from snake_trex.rl.noise_rollout import (
        NoiseSchedule,
        last_checkpoint,
        last_training_checkpoint,
        rollout_noise,
    )

    found = _checkpoints(checkpoints)
    try:
        ckpt = (
            last_training_checkpoint(found, p.data.n_train)
            if last_training
            else last_checkpoint(found)
        )
    except ValueError as err:
        raise fail(f"{checkpoints}: {err}") from None
    n = p.noise_rollout
    schedule = NoiseSchedule(n.levels, n.episodes_per_level)
    start = time.perf_counter()
    try:
        with task_envs_or_exit():
            trajectories = rollout_noise(
                ckpt,
                schedule,
                _rollout_settings(p, n.seed),
                p.env.kwargs(),
                progress=progress,
                workers=p.rollout.workers,
            )
    except CheckpointFileError as err:
        raise fail(str(err)) from None
    save_trajectories(out, trajectories, task=p.env.task)
    if summary is not None:
        totals = {
            "checkpoint_timestep": ckpt.timestep,
            "noise": [t.noise for t in trajectories],
            **_totals(p, trajectories),
        }
        write_metrics(summary, totals, params, "rollout_noise", start)
    typer.echo(
        f"{len(trajectories)} noise roll-outs of checkpoint {ckpt.timestep} "
        f"({len(schedule.levels)} levels) -> {out} ({time.perf_counter() - start:.0f} s)"
    )


def _load_net(path: Path, p, sizes: tuple[int, int]):  # type: ignore[no-untyped-def]
    """The reward net of ``path``, or exit 2 naming it when it is not one the params' task
    (its observation and action ``sizes``) and ``reward_net.inputs`` can use (a net
    trained on other inputs included)."""
    from snake_trex.preference.prefnet import PrefNetFileError, load_prefnet

    obs_dim, action_dim = sizes
    try:
        return load_prefnet(
            path, obs_dim=obs_dim, inputs=p.reward_net.inputs, action_dim=action_dim
        )
    except PrefNetFileError as err:
        raise fail(str(err)) from None


def _task_sizes(p) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    """The observation and action sizes of the params' task (to refuse a reward net of
    another)."""
    from snake_trex.commands._envs import task_envs_or_exit
    from snake_trex.envs.tasks import task_shapes

    with task_envs_or_exit():
        obs_shape, action_shape = task_shapes(**p.env.kwargs())
    return obs_shape[0], action_shape[0]


def _task_obs_dim(p) -> int:  # type: ignore[no-untyped-def]
    """The observation size of the params' task (an unmeasurable task: exit 2)."""
    return _task_sizes(p)[0]


def _learned_reward(p, approach: str, agent: int, reward_dir: Path, demonstrations: Path):  # type: ignore[no-untyped-def]
    """The agent's reward from ``policy.*`` (docs/rl.md) and the nets it uses."""
    from snake_trex.commands._demonstrations import load_split_or_exit
    from snake_trex.preference.reward_inputs import trajectory_inputs
    from snake_trex.rl.learned_reward import LearnedReward, support_bound
    from snake_trex.rl.policy import net_for_agent

    pol = p.policy
    if pol.reward_ensemble == "single":
        seeds = [net_for_agent(agent, p.reward_net.seeds)]
    else:
        seeds = list(p.reward_net.seeds)
    paths = [reward_dir / f"{approach}_{s}.pt" for s in seeds]
    sizes = _task_sizes(p)
    reward = LearnedReward(
        tuple(_load_net(path, p, sizes) for path in paths),
        ensemble=pol.reward_ensemble,
        std_weight=pol.ensemble_std_weight,
        ctrl_cost=pol.ctrl_cost,
        inference=pol.inference,
        net_normalization=pol.net_normalization,
        net_clip=pol.net_clip,
    )
    if pol.reward_bound == "demonstrations":
        train, _ = load_split_or_exit(
            demonstrations, p.data.n_train, p.data.n_test, p.env.task, p.reward_net.inputs
        )
        reward = support_bound(reward, [trajectory_inputs(t, reward.layout) for t in train])
    return reward, seeds, paths


def _relabel_callback(p, approach: str, reward, seeds: list[int], demonstrations: Path):  # type: ignore[no-untyped-def]
    """The relabelling rounds of ``relabel.*`` (issue 20 (h)) for an agent on ``reward``."""
    from snake_trex.commands._demonstrations import load_split_or_exit
    from snake_trex.preference.approaches import get_approach
    from snake_trex.preference.noise_ranking import net_tuples
    from snake_trex.rl.relabel import RelabelCallback, RelabelSettings

    k = get_approach(approach).tuple_size
    if k != 2:
        raise fail(
            f"relabel.rounds: the teacher labels pairs; --approach {approach} has {k}-tuples"
        )
    train, _ = load_split_or_exit(
        demonstrations, p.data.n_train, p.data.n_test, p.env.task, p.reward_net.inputs
    )
    # each net's offline tuples as train-reward drew them (reward_net.demonstrations is
    # checkpoints, config.Params checks): the same generator per seed, the same bytes
    offline = [net_tuples(p, approach, seed, train=train)[0] for seed in seeds]
    return RelabelCallback(
        reward,
        offline,
        train,
        RelabelSettings(**p.relabel.model_dump()),
        p.reward_net.train_config(),
        p.data.sub_len,
        _rollout_settings(p, None),
        p.policy.total_timesteps,
        p.env.kwargs(),
    )


def _train(p, reward, ppo, seed: int, agent_dir: Path, progress: bool, steps=None, callbacks=()):  # type: ignore[no-untyped-def]
    """One agent (or control) with the policy stage's settings; its curve in its directory."""
    from snake_trex.commands._envs import task_envs_or_exit
    from snake_trex.rl.policy import train_policy as train_agent  # not the command below

    with task_envs_or_exit():
        return train_agent(
            reward,
            ppo,
            seed=seed,
            out_dir=agent_dir,
            target_velocity=p.rollout.target_velocity,
            normalize_reward=p.policy.normalize_reward,
            env_kwargs=p.env.kwargs(),
            progress=progress,
            curve_path=agent_dir / CURVE_NAME,
            total_timesteps=steps,
            callbacks=callbacks,
        )


def train_policy(
    params: Path = PARAMS_OPTION,
    approach: str = typer.Option(..., help="Preference approach of the reward net."),
    agent: int = typer.Option(..., min=0, help="Agent index a; also the PPO seed."),
    reward_dir: Path = typer.Option(Path("models/reward"), help="Directory of reward nets."),
    demonstrations: Path = DEMOS_OPTION,
    out: Path = typer.Option(Path("models/policy"), help="Directory for the agent."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Train agent a with PPO on a learned reward (section 5.2, table A.2).

    The agent's directory holds its checkpoint, ``agent.json`` and its learning curve
    (``curve.tsv``), so the stage's one output is cacheable (DVC's run-cache).
    """
    from snake_trex.commands._params import check_approach, load_params_or_exit

    setup_logging()
    p = load_params_or_exit(params)
    check_approach(p, approach)
    if agent not in p.policy.agents:
        raise fail(f"--agent: {agent} is not in policy.agents {list(p.policy.agents)}")
    reward, seeds, paths = _learned_reward(p, approach, agent, reward_dir, demonstrations)
    from snake_trex.rl.ppo_config import PPOConfig

    agent_dir = out / f"{approach}_{agent}"
    relabel = []
    if p.relabel.rounds:
        relabel = [_relabel_callback(p, approach, reward, seeds, demonstrations)]
    ckpt = _train(
        p, reward, PPOConfig.from_section(p.policy), agent, agent_dir, progress, None, relabel
    )
    summary = {
        "approach": approach,
        "agent": agent,
        "net_seed": seeds[0],
        "net_seeds": seeds,
        "nets": [str(path) for path in paths],
        "reward": reward.describe(),
    }
    if relabel:
        summary["relabel"] = _save_relabelled(relabel[0], p, approach, seeds, agent_dir)
    write_json(agent_dir / "agent.json", summary)
    typer.echo(f"agent {approach}/{agent} on {', '.join(map(str, paths))} -> {ckpt.model_path}")


def _save_relabelled(callback, p, approach: str, seeds: list[int], agent_dir: Path) -> dict:  # type: ignore[no-untyped-def]
    """The relabelled nets beside the agent, and what ``agent.json`` says of the rounds
    (their records reach the evaluation's metrics with the rest of ``agent.json``)."""
    from snake_trex.preference.prefnet import save_prefnet

    nets = []
    for seed, net in zip(seeds, callback.reward.nets, strict=True):
        path = agent_dir / f"reward_{approach}_{seed}.pt"
        save_prefnet(path, net)
        nets.append(path.name)
    return {
        "settings": p.relabel.model_dump(),
        "labels": p.relabel.label_budget,
        "nets": nets,
        "rounds": callback.records,
    }


def train_control(
    params: Path = PARAMS_OPTION,
    kind: str = typer.Option(..., help="untrained, untrained_log_std_0 or ground_truth."),
    out: Path = typer.Option(Path("models/control"), help="Directory for the control agent."),
    seed: int | None = typer.Option(
        None, min=0, max=2**32 - 1, help="PPO seed (default: controls.seed); a study's agent."
    ),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """A control agent through the policy stage's code: untrained, or on the true reward."""
    from snake_trex.commands._params import load_params_or_exit

    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.config import CONTROL_KINDS

    if kind not in p.controls.kinds:
        known = ", ".join(p.controls.kinds) or "none"
        raise fail(f"--kind: {kind!r} is not in controls.kinds ({known}; all: {CONTROL_KINDS})")
    from snake_trex.rl.ppo_config import PPOConfig

    # untrained_log_std_0: PPO1's default initial std 1.0
    ppo = PPOConfig.from_section(
        p.policy, **({"log_std_init": 0.0} if kind == "untrained_log_std_0" else {})
    )
    agent_dir = out / kind
    steps = p.policy.total_timesteps if kind == "ground_truth" else 0
    seed = p.controls.seed if seed is None else seed
    ckpt = _train(p, None, ppo, seed, agent_dir, progress, steps)
    write_json(
        agent_dir / "agent.json",
        {"control": kind, "agent": seed, "log_std_init": ppo.log_std_init},
    )
    typer.echo(f"control {kind} -> {ckpt.model_path}")


def evaluate_policy(
    params: Path = PARAMS_OPTION,
    policy: Path = typer.Option(..., help="Agent directory written by train-policy."),
    out: Path = typer.Option(..., help="JSON file for ĝ^d, ĝ^{r_p} and the true return."),
    curve: Path | None = typer.Option(None, help="Publish the agent's learning curve here."),
) -> None:
    """Evaluate a trained agent: mean action and sampled actions over seeds (section 5.2).

    With --curve, the agent's learning curve (``curve.tsv`` in its directory) is copied
    there too (the committed, plotted copy under repro/curves/).
    """
    from snake_trex.commands._envs import task_envs_or_exit
    from snake_trex.commands._metrics import write_metrics
    from snake_trex.commands._params import load_params_or_exit

    start = time.perf_counter()
    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.rl.checkpoints import CheckpointFileError
    from snake_trex.rl.policy import evaluate_agent, protocol_summary

    ckpts = _checkpoints(policy)
    if len(ckpts) != 1:
        raise fail(f"{policy}: expected one trained agent, found {len(ckpts)} checkpoints")
    agent_info = read_json(policy / "agent.json")
    pol = p.policy
    try:
        with task_envs_or_exit():
            episodes = evaluate_agent(
                ckpts[0], _rollout_settings(p, None), pol.evaluation_seeds, p.env.kwargs()
            )
    except CheckpointFileError as err:
        raise fail(str(err)) from None
    protocols = {
        name: {
            "episodes": [e.to_dict() for e in eps],
            "summary": protocol_summary(eps, pol.min_distance),
        }
        for name, eps in episodes.items()
    }
    cell = protocols[pol.table_protocol]["summary"]
    result = {
        "task": p.env.task,
        "table_protocol": pol.table_protocol,
        "distance": cell["distance_mean"],
        "power_reward": cell.get("power_reward_mean"),
        "ground_truth_return": cell["ground_truth_return_mean"],
        "kept": cell["distance_mean"] >= pol.min_distance,
        "protocols": protocols,
    }
    if curve is not None:
        _publish_curve(policy / CURVE_NAME, curve)
    write_metrics(out, {**agent_info, **result}, params, "evaluate_policy", start)
    summary = {k: v["summary"] for k, v in protocols.items()}
    typer.echo(
        f"{policy}: "
        + "; ".join(
            f"{k}: distance {v['distance_mean']:.3f} m, "
            + (f"power {v['power_reward_mean']:.1f}, " if "power_reward_mean" in v else "")
            + f"return {v['ground_truth_return_mean']:.1f}"
            for k, v in summary.items()
        )
    )


def register(app: typer.Typer) -> None:
    app.command("demonstrate")(demonstrate)
    app.command("rollout")(rollout)
    app.command("rollout-noise")(rollout_noise)
    app.command("train-policy")(train_policy)
    app.command("train-control")(train_control)
    app.command("evaluate-policy")(evaluate_policy)
