"""A stage's metrics file with its provenance record (:mod:`snake_trex.pipeline.provenance`).

Imported inside the commands that write one, never at a command module's top (a
top-level import would make every stage depend on the provenance code; docs/pipeline.md,
"What a stage depends on").
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from snake_trex.commands._common import write_json
from snake_trex.pipeline.provenance import collect_provenance


def write_metrics(
    path: Path, payload: dict[str, Any], params: Path, stage: str, start: float
) -> None:
    """``write_json`` with the stage's provenance record under ``"provenance"``.

    ``start`` is the stage's ``time.perf_counter()`` at its beginning (for the wall time).
    """
    record = collect_provenance(params, stage, time.perf_counter() - start)
    write_json(path, {**payload, "provenance": record})
