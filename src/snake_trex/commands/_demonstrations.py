"""The train / test demonstrations of a trajectory file (section 4.1), or exit 2.

Imported inside the commands that read demonstrations, never at a command module's top
(a top-level import would make every stage depend on the trajectory file's code; docs/
pipeline.md, "What a stage depends on").
"""

from __future__ import annotations

from pathlib import Path

from snake_trex.commands._common import fail
from snake_trex.preference.trajectories import (
    TrajectoryFileError,
    load_trajectories,
    split_train_test,
)


def load_split_or_exit(  # type: ignore[no-untyped-def]
    path: Path, n_train: int, n_test: int, task: str | None = None, inputs: str = "observation"
):
    """The train / test demonstrations of ``path`` (section 4.1), or exit 2 naming the file
    (also when they were rolled out on another ``task`` than the parameters', or lack the
    steps' arrays the reward nets' ``inputs`` need: ``reward_net.inputs``)."""
    try:
        trajectories = load_trajectories(path, task, inputs)
        return split_train_test(trajectories, n_train, n_test)
    except (TrajectoryFileError, ValueError) as err:
        raise fail(f"{path}: {err}" if str(path) not in str(err) else str(err)) from None
