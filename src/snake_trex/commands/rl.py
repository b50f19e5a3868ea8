"""RL stage commands: demonstrator, roll-outs, PPO on the learned reward, evaluation."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from snake_trex.commands._common import (
    PARAMS_OPTION,
    check_approach,
    fail,
    load_params_or_exit,
    read_json,
    setup_logging,
    write_json,
    write_metrics,
)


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
    seed: int | None = typer.Option(None, help="Override demonstrator.seed."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Train the PPO demonstrator on the ground-truth reward (section 4.1, table A.1)."""
    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.curriculum import TargetVelocityCurriculum
    from snake_trex.rl.demonstrator import train_demonstrator
    from snake_trex.rl.ppo import PPOConfig

    d = p.demonstrator
    ppo = PPOConfig(**d.model_dump(include=set(PPOConfig.model_fields)))
    result = train_demonstrator(
        out,
        ppo,
        seed=d.seed if seed is None else seed,
        checkpoint_every=d.checkpoint_every,
        curriculum=TargetVelocityCurriculum(**d.curriculum.model_dump()),
        env_kwargs=p.env.kwargs(),
        progress=progress,
    )
    typer.echo(f"{len(result.checkpoints)} checkpoints in {out} ({result.wall_time_s:.0f} s)")


def rollout(
    params: Path = PARAMS_OPTION,
    checkpoints: Path = typer.Option(Path("data/checkpoints"), help="Checkpoint directory."),
    out: Path = typer.Option(Path("data/demonstrations.npz"), help="Trajectory file."),
    summary: Path | None = typer.Option(None, help="Write per-trajectory totals as JSON."),
    seed: int | None = typer.Option(None, help="Override rollout.seed."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Roll every checkpoint out for one Λ-step episode (section 4.1, steps 2-4)."""
    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.rl.rollout import rollout_checkpoints
    from snake_trex.trajectories import save_trajectories

    ckpts = _checkpoints(checkpoints)
    settings = _rollout_settings(p, seed)
    start = time.perf_counter()
    trajectories = rollout_checkpoints(ckpts, settings, p.env.kwargs(), progress=progress)
    save_trajectories(out, trajectories)
    if summary is not None:
        write_metrics(
            summary,
            {
                "timestep": [t.timestep for t in trajectories],
                "distance": [t.cumulative_distance for t in trajectories],
                "return": [t.cumulative_reward for t in trajectories],
                "power_reward": [t.cumulative_power_reward for t in trajectories],
            },
            params,
            "rollout",
            start,
        )
    typer.echo(f"{len(trajectories)} trajectories -> {out} ({time.perf_counter() - start:.0f} s)")


def train_policy(
    params: Path = PARAMS_OPTION,
    approach: str = typer.Option(..., help="Preference approach of the reward net."),
    agent: int = typer.Option(..., help="Agent index a; also the PPO seed."),
    reward_dir: Path = typer.Option(Path("models/reward"), help="Directory of reward nets."),
    out: Path = typer.Option(Path("models/policy"), help="Directory for the agent."),
    net_seed: int | None = typer.Option(None, help="Reward net seed (default: agent mod 3)."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Train agent a with PPO on a learned reward (section 5.2, table A.2)."""
    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.prefnet import PrefNetFileError, load_prefnet
    from snake_trex.rl.policy import net_for_agent, train_policy
    from snake_trex.rl.ppo import PPOConfig

    check_approach(p, approach)
    seed = net_for_agent(agent, p.reward_net.seeds) if net_seed is None else net_seed
    net_path = reward_dir / f"{approach}_{seed}.pt"
    try:
        net = load_prefnet(net_path)
    except PrefNetFileError as err:
        raise fail(str(err)) from None
    ppo = PPOConfig(**p.policy.model_dump(include=set(PPOConfig.model_fields)))
    agent_dir = out / f"{approach}_{agent}"
    ckpt = train_policy(
        net,
        ppo,
        seed=agent,
        out_dir=agent_dir,
        target_velocity=p.rollout.target_velocity,
        normalize_reward=p.policy.normalize_reward,
        env_kwargs=p.env.kwargs(),
        progress=progress,
    )
    write_json(
        agent_dir / "agent.json",
        {"approach": approach, "agent": agent, "net_seed": seed, "net": str(net_path)},
    )
    typer.echo(f"agent {approach}/{agent} on {net_path} -> {ckpt.model_path}")


def evaluate_policy(
    params: Path = PARAMS_OPTION,
    policy: Path = typer.Option(..., help="Agent directory written by train-policy."),
    out: Path = typer.Option(..., help="JSON file for ĝ^d, ĝ^{r_p} and the true return."),
    seed: int | None = typer.Option(None, help="Override rollout.seed."),
) -> None:
    """Roll a trained agent out for one Λ-step episode (section 5.2)."""
    start = time.perf_counter()
    setup_logging()
    p = load_params_or_exit(params)
    from snake_trex.rl.policy import evaluate_policy

    ckpts = _checkpoints(policy)
    if len(ckpts) != 1:
        raise fail(f"{policy}: expected one trained agent, found {len(ckpts)} checkpoints")
    settings = _rollout_settings(p, seed)
    result = evaluate_policy(ckpts[0], settings, p.env.kwargs(), p.policy.min_distance)
    agent_info = read_json(policy / "agent.json")
    write_metrics(out, {**agent_info, **result.to_dict()}, params, "evaluate_policy", start)
    typer.echo(
        f"{policy}: distance {result.distance:.3f} m, power {result.power_reward:.1f}, "
        f"return {result.ground_truth_return:.1f}"
    )


def register(app: typer.Typer) -> None:
    app.command("demonstrate")(demonstrate)
    app.command("rollout")(rollout)
    app.command("train-policy")(train_policy)
    app.command("evaluate-policy")(evaluate_policy)
