"""Simulated snake robot environments (thesis section 2.4)."""

from __future__ import annotations

import os


def use_offscreen_gl() -> None:
    """Choose EGL for MuJoCo's renderer where there is no display, unless the user chose a
    backend. MuJoCo reads ``MUJOCO_GL`` when it is first imported: call this before."""
    if not os.environ.get("DISPLAY"):
        os.environ.setdefault("MUJOCO_GL", "egl")
