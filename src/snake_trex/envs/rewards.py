"""Ground-truth reward of the snake task: velocity tracking x power efficiency.

Eqs. 2.28a-2.30a of the thesis (after Bing et al.):

* ``r_v = (1 - |v_t - v| / a1) ** (1 / a2)``        (eq. 2.28a)
* ``r_p = r_max * |1 - P_hat| ** (b1 ** -2)``          (eq. 2.29a)
* ``r   = r_v * r_p``                                   (eq. 2.30a)

with a1 = a2 = 0.2, b1 = 0.6, r_max = 1 (the maximum demonstration return printed in
table 5.3, ``paper_tables/table_5_3.csv``, is just below 1000 over 1000 steps, which
confirms r_max = 1).

Documented deviations from the printed equations:

* the base of r_v is clipped at 0. The original left it unclipped: with exponent
  1 / a2 = 5 a speed error above a1 gave a small *negative* reward, and any
  non-integer exponent gives NaN;
* P_hat is clipped to [0, 1] before eq. 2.29a (joint speeds under random actions
  exceed the 25 rad/s of the normalisation, and |1 - P_hat| would otherwise grow
  again for P_hat > 1, rewarding more power).

All functions are pure and accept scalars or numpy arrays.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

A1 = 0.2
A2 = 0.2
B1 = 0.6
R_MAX = 1.0
# P_hat = P / (max force * gear * max joint speed) = P / (20 N m * 1 * 25 rad/s).
POWER_NORMALISATION = 20.0 * 1.0 * 25.0


def velocity_reward(
    velocity: ArrayLike, target_velocity: ArrayLike, a1: float = A1, a2: float = A2
) -> np.ndarray | float:
    """Velocity reward r_v of eq. 2.28a, base clipped to [0, 1]."""
    if isinstance(velocity, float | int) and isinstance(target_velocity, float | int):
        # Scalar fast path (the environment calls this every step).
        base = 1.0 - abs(target_velocity - velocity) / a1
        return math.nan if math.isnan(base) else min(max(base, 0.0), 1.0) ** (1.0 / a2)
    base = 1.0 - np.abs(np.asarray(target_velocity) - np.asarray(velocity)) / a1
    result = np.clip(base, 0.0, 1.0) ** (1.0 / a2)
    return result if np.ndim(result) else float(result)


def normalized_power(
    actuator_force: np.ndarray,
    joint_velocity: np.ndarray,
    normalisation: float = POWER_NORMALISATION,
) -> float:
    """P_hat: mean over joints of |force * joint speed|, divided by 500 W, clipped to [0, 1]."""
    power = float(np.dot(np.abs(actuator_force), np.abs(joint_velocity))) / len(joint_velocity)
    return min(max(power / normalisation, 0.0), 1.0)


def power_reward(
    power_normalized: ArrayLike, b1: float = B1, r_max: float = R_MAX
) -> np.ndarray | float:
    """Power-efficiency reward r_p of eq. 2.29a (P_hat clipped to [0, 1])."""
    if isinstance(power_normalized, float | int):
        if math.isnan(power_normalized):
            return math.nan
        return r_max * (1.0 - min(max(power_normalized, 0.0), 1.0)) ** (b1**-2)
    p_hat = np.clip(np.asarray(power_normalized, dtype=float), 0.0, 1.0)
    result = r_max * np.abs(1.0 - p_hat) ** (b1**-2)
    return result if np.ndim(result) else float(result)


def ground_truth_reward(
    velocity: ArrayLike,
    target_velocity: ArrayLike,
    power_normalized: ArrayLike,
    a1: float = A1,
    a2: float = A2,
    b1: float = B1,
    r_max: float = R_MAX,
) -> np.ndarray | float:
    """Total reward r = r_v * r_p of eq. 2.30a."""
    return velocity_reward(velocity, target_velocity, a1, a2) * power_reward(
        power_normalized, b1, r_max
    )
