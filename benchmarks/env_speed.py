"""Speed and stability of the snake model (issue: environment performance).

Prints, measured in one run on one core:

* raw ``mj_step`` rate of the model at the chosen substep, in control steps/s;
* ``env.step`` rate of ``snake_trex/PlanarSnake-v0`` and its overhead over raw stepping;
* Gymnasium's ``Swimmer-v5`` ``env.step`` rate as a reference peer.

``--sweep`` also measures every (wheel shape, substep) candidate: control steps/s under
uniform random actions, the highest any body rose above the floor, NaN and MuJoCo
instability warnings, and the default gait's distance. That sweep is how the physics
substep was chosen (docs/environment.md, "Physics substep").

Usage: ``python benchmarks/env_speed.py [--steps 5000] [--sweep]``
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import snake_trex  # first: the stages' kernel pins (snake_trex._kernels)

# isort: split
import gymnasium as gym
import mujoco
import numpy as np

from snake_trex.envs.gait import GaitController
from snake_trex.envs.model import CTRL_RANGE, build_snake_xml
from snake_trex.envs.snake import PlanarSnakeEnv

CANDIDATES = [(0.0125, 4), (0.01, 5), (0.005, 10), (0.0025, 20)]


def raw_rate(model: mujoco.MjModel, frame_skip: int, steps: int, seed: int = 0) -> float:
    """Control steps/s of bare ``mj_step`` under uniform random controls."""
    data = mujoco.MjData(model)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-CTRL_RANGE, CTRL_RANGE, size=(steps, model.nu))
    start = time.perf_counter()
    for a in actions:
        data.ctrl[:] = a
        mujoco.mj_step(model, data, nstep=frame_skip)
    return steps / (time.perf_counter() - start)


def stability(model: mujoco.MjModel, frame_skip: int, steps: int = 1000, seed: int = 0) -> dict:
    """Highest body above the floor, NaN and instability warnings under random actions."""
    data = mujoco.MjData(model)
    rng = np.random.default_rng(seed)
    max_height = 0.0
    nan = False
    for _ in range(steps):
        data.ctrl[:] = rng.uniform(-CTRL_RANGE, CTRL_RANGE, size=model.nu)
        mujoco.mj_step(model, data, nstep=frame_skip)
        nan |= bool(np.isnan(data.qpos).any())
        max_height = max(max_height, float(data.xpos[1:, 2].max()))
    warnings = int(data.warning[mujoco.mjtWarning.mjWARN_BADQACC].number)
    return {"max_height": max_height, "nan": nan, "badqacc_warnings": warnings}


def env_rate(env: gym.Env, steps: int, seed: int = 0) -> float:
    """``env.step`` calls/s under uniform random actions (resets excluded from timing)."""
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(steps)]
    elapsed = 0.0
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            elapsed += time.perf_counter() - start
            env.reset()
            start = time.perf_counter()
    elapsed += time.perf_counter() - start
    return steps / elapsed


def gait_distance(timestep: float, frame_skip: int, wheel: str) -> float:
    """Distance of the default gait in 1000 steps on the model variant."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "snake.xml"
        path.write_text(build_snake_xml(timestep, wheel=wheel))
        env = PlanarSnakeEnv(timestep=timestep, frame_skip=frame_skip, model_path=path)
    obs, _ = env.reset(seed=0)
    ctrl = GaitController()
    total = 0.0
    for k in range(1000):
        obs, _, _, _, info = env.step(ctrl.act(obs, k * env.dt))
        total += info["distance"]
    return total


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--sweep", action="store_true")
    args = parser.parse_args()
    print(f"machine: {platform.processor() or platform.machine()}, cores {os.cpu_count()}")
    print(f"snake_trex {snake_trex.__version__}, mujoco {mujoco.__version__}")

    if args.sweep:
        print("\nwheel     substep   skip  ctrl steps/s  max height  NaN  warnings  gait m")
        for wheel in ("sphere", "cylinder"):
            for timestep, skip in CANDIDATES:
                model = mujoco.MjModel.from_xml_string(build_snake_xml(timestep, wheel=wheel))
                rate = raw_rate(model, skip, args.steps)
                st = stability(model, skip)
                dist = gait_distance(timestep, skip, wheel)
                print(
                    f"{wheel:9s} {timestep * 1000:5.1f} ms {skip:5d} {rate:13.0f}"
                    f" {st['max_height']:10.3f} {st['nan']!s:>4} {st['badqacc_warnings']:9d}"
                    f" {dist:7.2f}"
                )

    env = gym.make("snake_trex/PlanarSnake-v0")
    core = env.unwrapped
    raw = raw_rate(core.model, core.frame_skip, args.steps)
    stepped = env_rate(env, args.steps)
    swimmer = env_rate(gym.make("Swimmer-v5"), args.steps)
    overhead = raw / stepped - 1.0
    print(
        f"\nchosen model: substep {core.model.opt.timestep * 1000:g} ms x {core.frame_skip}"
        f" = {core.dt * 1000:g} ms control step ({1 / core.dt:g} Hz)"
    )
    print(f"raw mj_step:          {raw:8.0f} control steps/s")
    print(f"PlanarSnake env.step: {stepped:8.0f} steps/s")
    print(f"raw / env.step:       {raw / stepped:8.3f}  (wrapper overhead {overhead:.1%})")
    print(f"Swimmer-v5 env.step:  {swimmer:8.0f} steps/s (reference peer)")
    if not math.isfinite(overhead):
        raise SystemExit("non-finite measurement")


if __name__ == "__main__":
    main()
