"""Shared test set-up: the repository's paths and one hypothesis profile for every test."""

from __future__ import annotations

from pathlib import Path

from hypothesis import settings

from snake_trex.envs import use_offscreen_gl

use_offscreen_gl()  # before anything imports MuJoCo: offscreen rendering via EGL

ROOT = Path(__file__).resolve().parents[1]
"""The repository root (params.yaml, dvc.yaml, paper_tables/)."""

# Examples run numpy / torch code whose first call can be slow: no per-example deadline.
settings.register_profile("snake-trex", deadline=None)
settings.load_profile("snake-trex")
