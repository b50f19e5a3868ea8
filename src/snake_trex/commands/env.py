"""``repro gait``: one episode of the serpenoid gait-equation baseline."""

from __future__ import annotations

import math
from pathlib import Path

import typer


def gait(
    lambda_deg: float = typer.Option(110.0, "--lambda", help="Phase lag between joints (deg)."),
    alpha_deg: float = typer.Option(80.0, "--alpha", help="Amplitude (deg)."),
    omega: float = typer.Option(0.75 * math.pi, help="Angular frequency (rad/s)."),
    y: float = typer.Option(0.2, help="Head-to-tail amplitude growth factor."),
    target_velocity: float = typer.Option(0.1, help="Target velocity v_t (m/s)."),
    steps: int = typer.Option(1000, help="Control steps (20 Hz)."),
    seed: int = typer.Option(0, min=0, max=2**32 - 1, help="Seed of the environment's reset."),
    gif: Path | None = typer.Option(None, help="Also write a GIF of the first 300 steps."),
    picture: Path | None = typer.Option(None, help="Also write a PNG of the model at rest."),
) -> None:
    """Run the gait equation for one episode; print distance, velocity, power and return."""
    if gif is not None or picture is not None:
        from snake_trex.envs import use_offscreen_gl

        use_offscreen_gl()
    from rich.console import Console
    from rich.table import Table

    from snake_trex.envs.gait import GaitController, GaitParameters, run_gait_episode
    from snake_trex.envs.snake import PlanarSnakeEnv

    try:
        params = GaitParameters(lambda_deg=lambda_deg, alpha_deg=alpha_deg, omega=omega, y=y)
        env = PlanarSnakeEnv(target_velocity=target_velocity, episode_length=steps)
    except ValueError as err:
        raise typer.BadParameter(str(err)) from err
    result = run_gait_episode(env, GaitController(params), seed=seed)
    table = Table(title=f"Gait equation, {steps} steps, v_t = {target_velocity} m/s, seed {seed}")
    for column in ("distance (m)", "mean velocity (m/s)", "mean power efficiency r_p", "return"):
        table.add_column(column, justify="right")
    table.add_row(
        f"{result.distance:.3f}",
        f"{result.mean_velocity:.4f}",
        f"{result.mean_power_reward:.4f}",
        f"{result.episode_return:.2f}",
    )
    Console().print(table)
    if gif is not None or picture is not None:
        _pictures(params, target_velocity, seed, gif, picture)


def _pictures(params, target_velocity: float, seed: int, gif, picture) -> None:  # type: ignore[no-untyped-def]
    """The model at rest (PNG) and the gait's first 300 steps (GIF, every 3rd step)."""
    from snake_trex.envs.gait import GaitController
    from snake_trex.envs.snake import PlanarSnakeEnv
    from snake_trex.report.media import episode_frames, write_gif, write_png

    env = PlanarSnakeEnv(
        target_velocity=target_velocity,
        render_mode="rgb_array",
        render_width=320,
        render_height=240,
    )
    if picture is not None:
        env.reset(seed=seed)
        write_png(picture, env.render())
        typer.echo(f"model -> {picture}")
    if gif is not None:
        controller, step = GaitController(params), [0]

        def act(obs):  # type: ignore[no-untyped-def]
            step[0] += 1
            return controller.act(obs, (step[0] - 1) * env.dt)

        frames = episode_frames(env, act, 300, seed, target_velocity, every=3)
        write_gif(gif, frames, fps=20.0 / 3)
        typer.echo(f"gait -> {gif}")
    env.close()


def register(app: typer.Typer) -> None:
    app.command("gait")(gait)
