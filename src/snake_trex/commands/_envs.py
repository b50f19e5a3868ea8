"""Where a command makes its environments: a task they cannot be made of ends in one line.

Imported inside the commands that make environments (not at a module's top), so that only
their stages depend on it (docs/pipeline.md, "What a stage depends on").
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from snake_trex.commands._common import fail


@contextlib.contextmanager
def task_envs_or_exit() -> Iterator[None]:
    """Around the code where a command makes its environments: a task they cannot be made
    of (:class:`~snake_trex.envs.task_ids.TaskError`, e.g. one without an x position) ends
    in one line naming ``env.task``, exit 2. The environments are made before any step is
    trained or rolled out and before any output is written."""
    from snake_trex.envs.task_ids import TaskError

    try:
        yield
    except TaskError as err:
        raise fail(f"env.task: {err}") from None
