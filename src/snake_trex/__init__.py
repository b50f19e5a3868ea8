"""snake-trex: a reproduction of preference-based IRL (T-REX) on a MuJoCo snake robot.

Importing the package registers the Gymnasium environment ``snake_trex/PlanarSnake-v0``
and, before numpy and torch load, holds their kernels at AVX2 (:mod:`snake_trex._kernels`).
"""

from __future__ import annotations

from snake_trex._kernels import pin_kernels

pin_kernels()

import gymnasium  # noqa: E402 (after the kernels' variables)

__version__ = "0.1.0"

ENV_ID = "snake_trex/PlanarSnake-v0"

if ENV_ID not in gymnasium.registry:
    gymnasium.register(
        id=ENV_ID,
        entry_point="snake_trex.envs.snake:PlanarSnakeEnv",
        max_episode_steps=None,  # the environment truncates at its own episode length
    )

__all__ = ["ENV_ID", "__version__"]
