"""``snake_trex/PlanarSnake-v0``: forward locomotion with a target velocity (section 2.4).

Observation (27 values, the original environment's order; the thesis lists the same
parts in another order, section 2.4.1):

====== ===================================================================
index  content
====== ===================================================================
0-7    body hinge angles (rad)
8-15   body hinge angular velocities (rad/s)
16     heading angle: head yaw minus the direction head->target (degrees)
17     head velocimeter, x (forward) component (m/s)
18-25  absolute servo forces (N m)
26     target velocity v_t (m/s)
====== ===================================================================

The same ranges by name (``joint_angles`` ... ``target_velocity``):
:mod:`snake_trex.envs.input_groups`.

Action: 8 servo angle set-points in [-1.5, 1.5] rad (section 2.4.2), clipped.

Each control step (20 Hz) a target point is put 2 m ahead of the head along +x
(x = root x + 2, y = 0) and held fixed while the step is simulated. The velocity v is
the rate of approach to that fixed point, (distance before - distance after) / dt, and
the step's distance d is the approach in metres. Reward: eq. 2.30a (``rewards``).
Episodes last 1000 steps and are truncated, never terminated.

Rendering (Gymnasium's ``render_mode``): ``"rgb_array"`` returns a frame from MuJoCo's
offscreen renderer (``MUJOCO_GL=egl`` on a machine without a display), seen by a camera
that tracks the middle of the snake; ``"human"`` opens MuJoCo's viewer where a display
exists.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces

from snake_trex.envs import rewards
from snake_trex.envs.model import (
    CTRL_RANGE,
    DEFAULT_FRAME_SKIP,
    DEFAULT_TIMESTEP,
    MAX_FORCE,
    N_JOINTS,
    build_snake_xml,
)

OBS_DIM = 27
ACT_DIM = N_JOINTS
EPISODE_LENGTH = 1000
TARGET_AHEAD = 2.0
HEAD_OFFSET = 0.125  # head site, metres ahead of module 0's centre
_RESET_OPTIONS = frozenset({"target_velocity"})


class PlanarSnakeEnv(gym.Env[np.ndarray, np.ndarray]):
    """The 9-module wheeled snake of section 2.4 with the ground-truth reward (eq. 2.30a).

    Args:
        target_velocity: v_t used when ``reset`` gets no ``target_velocity`` option.
        episode_length: control steps before truncation (thesis: Λ = 1000).
        a1, a2, b1, r_max: reward parameters of eqs. 2.28a-2.29a.
        timestep, frame_skip: physics substep and substeps per control step;
            ``timestep * frame_skip`` is the control period (0.05 s, 20 Hz).
        reset_noise_scale: half-width of the uniform noise on the initial hinge angles.
        model_path: an MJCF file to load instead of the generated model.
        render_mode: None, ``"rgb_array"`` or ``"human"``.
        render_width, render_height: frame size of ``"rgb_array"`` in pixels.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array", "human"], "render_fps": 20}

    def __init__(
        self,
        target_velocity: float = 0.1,
        episode_length: int = EPISODE_LENGTH,
        a1: float = rewards.A1,
        a2: float = rewards.A2,
        b1: float = rewards.B1,
        r_max: float = rewards.R_MAX,
        timestep: float = DEFAULT_TIMESTEP,
        frame_skip: int = DEFAULT_FRAME_SKIP,
        reset_noise_scale: float = 0.01,
        model_path: str | Path | None = None,
        render_mode: str | None = None,
        render_width: int = 480,
        render_height: int = 360,
    ) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(
                f"render_mode: must be None or one of {self.metadata['render_modes']}, "
                f"got {render_mode!r}"
            )
        self.render_mode = render_mode
        self._render_size = (int(render_height), int(render_width))
        self._renderer: Any = None
        self._viewer: Any = None
        _check_target_velocity(target_velocity, "target_velocity")
        for name, value in (("a1", a1), ("a2", a2), ("b1", b1), ("r_max", r_max)):
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: must be a positive finite number, got {value!r}")
        if not (isinstance(episode_length, int) and episode_length > 0):
            raise ValueError(f"episode_length: must be a positive integer, got {episode_length!r}")
        if not (isinstance(frame_skip, int) and frame_skip > 0):
            raise ValueError(f"frame_skip: must be a positive integer, got {frame_skip!r}")
        if not (isinstance(timestep, int | float) and timestep > 0):
            raise ValueError(f"timestep: must be positive, got {timestep!r}")
        if not (isinstance(reset_noise_scale, int | float) and reset_noise_scale >= 0):
            raise ValueError(f"reset_noise_scale: must be >= 0, got {reset_noise_scale!r}")

        if model_path is None:
            self.model = mujoco.MjModel.from_xml_string(build_snake_xml(timestep=timestep))
        else:
            path = Path(model_path)
            if not path.is_file():
                raise ValueError(f"model_path: no such file {path}")
            self.model = mujoco.MjModel.from_xml_path(str(path))
            self.model.opt.timestep = timestep
        self.data = mujoco.MjData(self.model)
        self.frame_skip = frame_skip
        self.dt = float(self.model.opt.timestep) * frame_skip
        self.episode_length = episode_length
        self.default_target_velocity = float(target_velocity)
        self.target_velocity = float(target_velocity)
        self.reward_params = {"a1": a1, "a2": a2, "b1": b1, "r_max": r_max}
        self.reset_noise_scale = float(reset_noise_scale)

        m = self.model
        hinge_ids = [m.joint(f"joint{i}").id for i in range(1, N_JOINTS + 1)]
        self._hinge_qpos = np.array([m.jnt_qposadr[j] for j in hinge_ids])
        self._hinge_qvel = np.array([m.jnt_dofadr[j] for j in hinge_ids])
        self._root_x = int(m.jnt_qposadr[m.joint("root_x").id])
        self._root_y = int(m.jnt_qposadr[m.joint("root_y").id])
        self._root_yaw = int(m.jnt_qposadr[m.joint("root_yaw").id])
        self._root_vx = int(m.jnt_dofadr[m.joint("root_x").id])
        self._root_vy = int(m.jnt_dofadr[m.joint("root_y").id])
        self._target_mocap = int(m.body_mocapid[m.body("target").id])
        self._force_adr = np.array(
            [m.sensor_adr[m.sensor(f"force{i}").id] for i in range(1, N_JOINTS + 1)]
        )
        self._gear = m.actuator_gear[:, 0].copy()
        self._power_normalisation = MAX_FORCE * float(self._gear.max()) * 25.0

        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(OBS_DIM,), dtype=np.float32)
        self.action_space = spaces.Box(-CTRL_RANGE, CTRL_RANGE, shape=(ACT_DIM,), dtype=np.float32)
        self._steps = 0
        self._episode_distance = 0.0
        self._episode_power_reward = 0.0
        # Views into MjData, fetched once: each attribute access builds a new array, and
        # the hinge and force entries are read as strided views where the model allows it
        # (the generated one does), not gathered by index every step.
        self._qpos = self.data.qpos
        self._qvel = self.data.qvel
        self._ctrl = self.data.ctrl
        self._sensordata = self.data.sensordata
        self._mocap_pos = self.data.mocap_pos
        self._hinge_angles = _strided(self._qpos, self._hinge_qpos)
        self._hinge_speeds = _strided(self._qvel, self._hinge_qvel)
        self._servo_forces = _strided(self._sensordata, self._force_adr)

    # -- geometry helpers -------------------------------------------------------------
    def _head_xy(self) -> tuple[float, float, float]:
        q = self._qpos
        yaw = float(q[self._root_yaw])
        x = float(q[self._root_x]) + HEAD_OFFSET * math.cos(yaw)
        y = float(q[self._root_y]) + HEAD_OFFSET * math.sin(yaw)
        return x, y, yaw

    def _place_target(self) -> tuple[float, float]:
        tx = float(self._qpos[self._root_x]) + TARGET_AHEAD
        self._mocap_pos[self._target_mocap, 0] = tx
        self._mocap_pos[self._target_mocap, 1] = 0.0
        return tx, 0.0

    def head_velocimeter_x(self) -> float:
        """Forward (head-frame x) speed of the head site, from the current state.

        Equal to MuJoCo's velocimeter reading after ``mj_forward`` (tested); computed
        from ``qvel`` so that it describes the state at the end of the control step.
        """
        yaw = float(self._qpos[self._root_yaw])
        v = self._qvel
        return float(v[self._root_vx]) * math.cos(yaw) + float(v[self._root_vy]) * math.sin(yaw)

    def pose(self) -> tuple[float, float, float]:
        """Root position x, y (m) and yaw (rad) of the snake: where it went, and its heading."""
        q = self._qpos
        return float(q[self._root_x]), float(q[self._root_y]), float(q[self._root_yaw])

    def _observation(self) -> np.ndarray:
        hx, hy, yaw = self._head_xy()
        tx = float(self._mocap_pos[self._target_mocap, 0])
        ty = float(self._mocap_pos[self._target_mocap, 1])
        heading = math.degrees(yaw - math.atan2(ty - hy, tx - hx))
        heading = (heading + 180.0) % 360.0 - 180.0
        obs = np.empty(OBS_DIM, dtype=np.float32)
        obs[0:8] = self._hinge_angles()
        obs[8:16] = self._hinge_speeds()
        obs[16] = heading
        obs[17] = self.head_velocimeter_x()
        np.abs(self._servo_forces(), out=obs[18:26])
        obs[26] = self.target_velocity
        return obs

    # -- gymnasium API ----------------------------------------------------------------
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        self.target_velocity = self.default_target_velocity
        if options:
            unknown = set(options) - _RESET_OPTIONS
            if unknown:
                raise ValueError(
                    f"options: unknown reset option(s) {sorted(unknown)}; "
                    f"known: {sorted(_RESET_OPTIONS)}"
                )
            if "target_velocity" in options:
                _check_target_velocity(options["target_velocity"], "options['target_velocity']")
                self.target_velocity = float(options["target_velocity"])
        mujoco.mj_resetData(self.model, self.data)
        if self.reset_noise_scale > 0:
            noise = self.np_random.uniform(
                -self.reset_noise_scale, self.reset_noise_scale, size=N_JOINTS
            )
            self.data.qpos[self._hinge_qpos] = noise
        self._place_target()
        mujoco.mj_forward(self.model, self.data)
        self._steps = 0
        self._episode_distance = 0.0
        self._episode_power_reward = 0.0
        return self._observation(), {"target_velocity": self.target_velocity}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if np.shape(action) != (ACT_DIM,):
            raise ValueError(f"action: expected shape ({ACT_DIM},), got {np.shape(action)}")
        if not np.isfinite(action).all():
            raise ValueError(f"action: must be finite, got {np.asarray(action).tolist()}")
        ctrl = self._ctrl
        np.minimum(np.maximum(action, -CTRL_RANGE, out=ctrl), CTRL_RANGE, out=ctrl)
        tx, ty = self._place_target()
        hx, hy, _ = self._head_xy()
        before = math.hypot(tx - hx, ty - hy)
        mujoco.mj_step(self.model, self.data, nstep=self.frame_skip)
        hx, hy, _ = self._head_xy()
        distance = before - math.hypot(tx - hx, ty - hy)
        velocity = distance / self.dt
        p_hat = rewards.normalized_power(
            self._servo_forces() * self._gear, self._hinge_speeds(), self._power_normalisation
        )
        p = self.reward_params
        r_v = rewards.velocity_reward(velocity, self.target_velocity, p["a1"], p["a2"])
        r_p = rewards.power_reward(p_hat, p["b1"], p["r_max"])
        self._steps += 1
        self._episode_distance += distance
        self._episode_power_reward += r_p
        truncated = self._steps >= self.episode_length
        info = {
            "distance": distance,
            "velocity": velocity,
            "power_normalized": p_hat,
            "reward_velocity": r_v,
            "reward_power": r_p,
            "target_velocity": self.target_velocity,
            "x_position": float(self._qpos[self._root_x]),
        }
        if truncated:
            info["episode_distance"] = self._episode_distance
            info["episode_power_reward"] = self._episode_power_reward
        return self._observation(), float(r_v * r_p), False, truncated, info

    # -- rendering --------------------------------------------------------------------
    def _camera(self) -> mujoco.MjvCamera:
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
        cam.trackbodyid = self.model.body(f"module{N_JOINTS // 2}").id
        cam.distance, cam.elevation, cam.azimuth = 5.0, -60.0, 90.0
        return cam

    def render(self) -> np.ndarray | None:
        """A frame (H, W, 3) uint8 for ``"rgb_array"``; draws the viewer for ``"human"``."""
        if self.render_mode == "rgb_array":
            if self._renderer is None:
                height, width = self._render_size
                self._renderer = mujoco.Renderer(self.model, height, width)
            self._renderer.update_scene(self.data, camera=self._camera())
            return self._renderer.render()
        if self.render_mode == "human":
            if self._viewer is None:
                import os

                if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
                    raise RuntimeError(
                        "render_mode 'human' needs a display; use 'rgb_array' (MUJOCO_GL=egl)"
                    )
                from mujoco import viewer

                self._viewer = viewer.launch_passive(self.model, self.data)
            self._viewer.sync()
            return None
        return None

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None


def _strided(array: np.ndarray, index: np.ndarray) -> Callable[[], np.ndarray]:
    """A reader of ``array[index]``: a fixed strided view when ``index`` is evenly spaced."""
    step = int(index[1] - index[0]) if len(index) > 1 else 1
    if step > 0 and np.array_equal(index, index[0] + step * np.arange(len(index))):
        view = array[int(index[0]) : int(index[-1]) + 1 : step]
        return lambda: view
    return lambda: array[index]


def _check_target_velocity(value: Any, name: str) -> None:
    if not (isinstance(value, int | float) and math.isfinite(value) and value >= 0):
        raise ValueError(f"{name}: must be a finite number >= 0 m/s, got {value!r}")
