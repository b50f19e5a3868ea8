"""``repro video`` and the ``media`` stage: the model picture and GIFs of episodes."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from snake_trex.commands._common import PARAMS_OPTION, fail, read_json


def _actor(directory: Path, timestep: int | None = None):  # type: ignore[no-untyped-def]
    """The policy of a checkpoint (or the one agent) in ``directory``, or exit 2."""
    from snake_trex.rl.actor import NumpyGaussianActor
    from snake_trex.rl.checkpoints import CheckpointFileError, list_checkpoints, load_checkpoint

    try:
        ckpts = list_checkpoints(directory)
    except FileNotFoundError as err:
        raise fail(str(err)) from None
    chosen = [c for c in ckpts if timestep is None or c.timestep == timestep]
    if timestep is None and len(ckpts) != 1:
        raise fail(f"{directory}: expected one trained agent, found {len(ckpts)}; pass --timestep")
    if not chosen:
        raise fail(f"--timestep: no checkpoint at timestep {timestep} in {directory}")
    try:
        model, vec_normalize = load_checkpoint(chosen[0])
    except CheckpointFileError as err:
        raise fail(str(err)) from None
    return NumpyGaussianActor.from_sb3(model, vec_normalize)


def _policy(actor, deterministic: bool, seed: int):  # type: ignore[no-untyped-def]
    import numpy as np

    rng = None if deterministic else np.random.default_rng(seed)
    return lambda obs: actor.act(obs.astype(np.float64), rng)


def video(
    params: Path = PARAMS_OPTION,
    policy: Path = typer.Option(..., help="An agent directory or a checkpoint directory."),
    timestep: int | None = typer.Option(
        None, min=0, help="Checkpoint to show (a directory of many)."
    ),
    out: Path = typer.Option(..., help="GIF to write."),
    steps: int = typer.Option(300, min=1, help="Control steps of the episode (20 per second)."),
    every: int = typer.Option(2, min=1, help="Keep every n-th step as a frame."),
    sampled: bool = typer.Option(False, "--sampled", help="Sample actions (default: the mean)."),
    seed: int = typer.Option(0, min=0, max=2**32 - 1, help="Seed of the reset and the sampling."),
    size: int = typer.Option(320, min=64, max=1920, help="Frame width in pixels (4:3)."),
) -> None:
    """Write a GIF of one episode of a trained agent or a demonstrator checkpoint."""
    from snake_trex.commands._params import load_params_or_exit

    p = load_params_or_exit(params)
    if out.suffix.lower() != ".gif":
        raise fail(f"--out: {out} must end in .gif")
    from snake_trex.envs import use_offscreen_gl

    use_offscreen_gl()
    from snake_trex.envs.snake import PlanarSnakeEnv
    from snake_trex.report.media import episode_frames, write_gif

    act = _policy(_actor(policy, timestep), not sampled, seed)
    env = PlanarSnakeEnv(
        **_snake_kwargs(p), render_mode="rgb_array", render_width=size, render_height=size * 3 // 4
    )
    frames = episode_frames(env, act, steps, seed, p.rollout.target_velocity, every)
    env.close()
    write_gif(out, frames, fps=20.0 / every)
    typer.echo(f"{len(frames)} frames -> {out}")


def _snake_kwargs(p) -> dict:  # type: ignore[no-untyped-def]
    """The snake's environment options, or exit 2 for a standard task's parameters."""
    try:
        return p.env.snake_kwargs()
    except ValueError as err:
        raise fail(f"{err}: pictures and GIFs are the snake's") from None


def media(
    params: Path = PARAMS_OPTION,
    checkpoints: Path = typer.Option(Path("data/checkpoints"), help="Demonstrator checkpoints."),
    demonstrations: Path = typer.Option(
        Path("repro/metrics/demonstrations.json"), help="rollout summary (picks the best)."
    ),
    policy_dir: Path = typer.Option(Path("models/policy"), help="Trained agents."),
    out: Path = typer.Option(Path("repro/media"), help="Directory for the picture and GIFs."),
    steps: int = typer.Option(200, min=1, help="Control steps per GIF."),
) -> None:
    """The model's picture, a GIF of the best demonstration and of agent 0 per approach."""
    from snake_trex.commands._params import load_params_or_exit

    p = load_params_or_exit(params)
    from snake_trex.envs import use_offscreen_gl

    use_offscreen_gl()
    import numpy as np

    from snake_trex.envs.snake import PlanarSnakeEnv
    from snake_trex.io import atomic_write_text
    from snake_trex.report.media import episode_frames, write_gif, write_png

    env = PlanarSnakeEnv(
        **_snake_kwargs(p), render_mode="rgb_array", render_width=480, render_height=360
    )
    env.reset(seed=0)
    write_png(out / "snake_model.png", env.render())
    env.close()
    summary = read_json(demonstrations)
    try:
        best = int(np.argmax(summary["return"]))
        best_timestep = int(summary["timestep"][best])
    except (KeyError, ValueError, TypeError) as err:
        raise fail(f"{demonstrations}: no per-trajectory returns ({err})") from None
    r = p.rollout
    steps = min(steps, r.steps)  # never beyond an evaluation episode
    shows = {
        "best_demonstration.gif": (_actor(checkpoints, best_timestep), r.seed + best),
        **{
            f"agent_{a}_{p.policy.agents[0]}.gif": (
                _actor(policy_dir / f"{a}_{p.policy.agents[0]}"),
                p.policy.evaluation_seeds[0],
            )
            for a in p.reward_net.approaches
        },
    }
    env = PlanarSnakeEnv(
        **_snake_kwargs(p), render_mode="rgb_array", render_width=320, render_height=240
    )
    written = {"snake_model.png": "the model at rest"}
    for name, (actor, seed) in shows.items():
        deterministic = not name.startswith("best_demonstration") or r.deterministic
        frames = episode_frames(
            env, _policy(actor, deterministic, seed), steps, seed, r.target_velocity, every=3
        )
        write_gif(out / name, frames, fps=20.0 / 3)
        written[name] = f"{steps} steps, seed {seed}, " + (
            "mean action" if deterministic else "sampled actions"
        )
    env.close()
    atomic_write_text(out / "index.json", json.dumps(written, indent=2, sort_keys=True) + "\n")
    typer.echo(f"{len(written)} pictures -> {out}")


def register(app: typer.Typer) -> None:
    app.command("video")(video)
    app.command("media")(media)
