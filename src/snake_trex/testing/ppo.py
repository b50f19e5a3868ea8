"""SB3's own PPO in place of LeanPPO, for tests and benchmarks that compare the two updates."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from stable_baselines3 import PPO

from snake_trex.rl import ppo


@contextmanager
def sb3_ppo() -> Iterator[None]:
    """Within the block, ``make_ppo`` builds SB3's ``PPO`` with the same arguments."""
    original = ppo.LeanPPO
    ppo.LeanPPO = lambda *args, update, inference, **kwargs: PPO(*args, **kwargs)  # type: ignore[assignment,misc]
    try:
        yield
    finally:
        ppo.LeanPPO = original  # type: ignore[misc]
