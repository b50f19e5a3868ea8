"""Pictures people would rather look at than read: the model, and GIFs of episodes.

Frames come from the environment's ``rgb_array`` rendering (MuJoCo's offscreen renderer;
``MUJOCO_GL=egl`` where there is no display), with the camera tracking the snake. GIFs
keep every ``every``-th control step, so a 300-step episode at 20 Hz plays in real time
at ``20 / every`` frames per second.
"""

from __future__ import annotations

import io
from collections.abc import Callable
from pathlib import Path

import numpy as np

from snake_trex.envs.snake import PlanarSnakeEnv
from snake_trex.io import atomic_write

Policy = Callable[[np.ndarray], np.ndarray]


def episode_frames(
    env: PlanarSnakeEnv,
    policy: Policy,
    steps: int,
    seed: int,
    target_velocity: float,
    every: int = 2,
) -> list[np.ndarray]:
    """Frames of one seeded episode of ``policy``; every ``every``-th step is kept."""
    if env.render_mode != "rgb_array":
        raise ValueError("env: needs render_mode='rgb_array'")
    if steps < 1 or every < 1:
        raise ValueError(f"steps and every must be >= 1, got {steps}, {every}")
    obs, _ = env.reset(seed=seed, options={"target_velocity": target_velocity})
    frames = [env.render()]
    for k in range(1, steps + 1):
        obs, *_ = env.step(policy(obs))
        if k % every == 0:
            frames.append(env.render())
    return frames


def write_gif(path: Path, frames: list[np.ndarray], fps: float, colors: int = 48) -> None:
    """An endlessly looping GIF of ``frames`` (written atomically).

    Every frame uses one palette of ``colors`` colours taken from the first frame, without
    dithering: the floor's smooth shading otherwise makes the file several times larger.
    """
    from PIL import Image

    if not frames:
        raise ValueError("frames: need at least one frame")
    first = Image.fromarray(frames[0]).quantize(colors=colors, dither=Image.Dither.NONE)
    images = [Image.fromarray(f).quantize(palette=first, dither=Image.Dither.NONE) for f in frames]
    buffer = io.BytesIO()
    images[0].save(
        buffer,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        duration=round(1000.0 / fps),
        loop=0,
        optimize=True,
    )
    atomic_write(path, lambda handle: handle.write(buffer.getvalue()))


def write_png(path: Path, frame: np.ndarray) -> None:
    """One frame as PNG (written atomically)."""
    import imageio.v3 as iio

    data = iio.imwrite("<bytes>", frame, extension=".png")
    atomic_write(path, lambda handle: handle.write(data))
