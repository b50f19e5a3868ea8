"""Shared test set-up: the repository's paths and one hypothesis profile for every test."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings

from snake_trex.envs import use_offscreen_gl

use_offscreen_gl()  # before anything imports MuJoCo: offscreen rendering via EGL
# no DVC usage report from the tests' dvc commands (the Makefile exports it too): a scratch
# repository of a test has no .dvc/config, and each report costs a process's CPU
os.environ.setdefault("DVC_NO_ANALYTICS", "1")

ROOT = Path(__file__).resolve().parents[1]
"""The repository root (params.yaml, dvc.yaml, paper_tables/)."""


STORE = "dvc-store"
"""The finished stages' DVC objects and run-cache kept in git (Makefile, ``store-save``):
no scratch copy of a test needs them."""


def one_line_exit_2(code: int, output: str, *named: str, prefix: str = "") -> None:
    """The bad-input rule: exit 2, one line that names the bad input, no traceback.

    Every string of ``named`` must be on the line, and the line must start with ``prefix``."""
    assert code == 2, output
    lines = output.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in output, lines
    assert lines[0].startswith(prefix) and all(name in lines[0] for name in named), lines


def cli_one_line_exit_2(  # type: ignore[no-untyped-def]
    result, *named: str, prefix: str = "", stream: str = "output"
) -> None:
    """``one_line_exit_2`` of a Typer/Click ``CliRunner`` result, on its ``stream``
    (``output``, or ``stderr`` where a command keeps stdout for its answer)."""
    one_line_exit_2(result.exit_code, getattr(result, stream), *named, prefix=prefix)


def tracked_files() -> list[str]:
    """The files a clone has (tracked, and untracked but not ignored), relative to ROOT,
    without :data:`STORE`."""
    out = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    return [
        line
        for line in out.stdout.splitlines()
        if not line.startswith(f"{STORE}/") and (ROOT / line).is_file()
    ]


def agent_metrics(distance: float, true_return: float, power_reward: float = 500.0) -> dict:
    """One agent's evaluation as a study's summary reads it (snake_trex.report.study.agent_row),
    both protocols alike."""
    return {
        "distance_mean_action": distance,
        "true_return_mean_action": true_return,
        "power_reward_mean_action": power_reward,
        "distance_sampled": distance,
        "true_return_sampled": true_return,
        "learned_return_end": 1.0,
        "true_return_end": true_return,
    }


def repro_params(cwd: Path, *args: str) -> None:
    """``repro params ARGS`` run in ``cwd``, in this process: the command no stage runs, and
    the same file the console script writes, without a process that spends ~2 s importing
    torch (its check of the loss names; the calibration's fixture merges 12 files)."""
    from contextlib import chdir

    from typer.testing import CliRunner

    from snake_trex.cli import app

    with chdir(cwd):
        result = CliRunner().invoke(app, ["params", *args])
    assert result.exit_code == 0, (args, result.output, result.exception)


# Examples run numpy / torch code whose first call can be slow: no per-example deadline.
settings.register_profile("snake-trex", deadline=None)
settings.load_profile("snake-trex")


@pytest.fixture
def indifferent_approach():  # type: ignore[no-untyped-def]
    """A pair approach, registered for one test, whose labels give no order (0.5, 0.5):
    what ``plackett_luce`` must refuse (issue 27)."""
    from snake_trex.preference.approaches import APPROACHES, Approach, register_approach

    approach = Approach(
        name="test_only_indifferent",
        tuple_size=2,
        label_fn=lambda t: np.full(np.shape(t), 0.5, np.float32),
        orders=False,
    )
    register_approach(approach)
    yield approach
    APPROACHES.pop(approach.name, None)
