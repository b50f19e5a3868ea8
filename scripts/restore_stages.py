"""Bring back every finished stage of a pipeline from DVC's run-cache, in one process,
and run none (``make store-restore``; docs/pipeline.md "Finished stages kept in the
repository").

``repro run-pipeline`` restores a finished stage as it runs one: one ``dvc repro
--single-item`` process per stage, which parses the pipeline's ``dvc.yaml`` and the growing
``dvc.lock`` again each time (about 11 s of CPU per stage of the calibration's 253, so 54
finished stages took 10 min on a new machine, 2026-12-25). Here DVC's own ``repro`` walks
the pipeline once, in dependency order, with a step that reproduces a stage only when the
run-cache has an entry for it (the deps it has now) and every output of that entry is in
the cache: then DVC checks the outputs out and writes the stage into ``dvc.lock``, as a
``dvc repro`` that finds the stage cached does. A stage with no such entry, or with a dep
missing (an upstream stage left), is left as it is, its command never started. Afterwards
``repro run-pipeline`` finds the restored stages up to date and runs the others.

Usage: ``python scripts/restore_stages.py PIPELINE...`` (paths of ``dvc.yaml`` files,
relative to the repository root, which is the working directory). Prints one line per
pipeline: the stages restored, already up to date, and left to run. Exit 2 with one line
when a pipeline file is missing.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path
from typing import Any


def restore(pipeline: str) -> tuple[int, int, int]:
    """(restored, up to date, left) stages of ``pipeline`` after restoring what the
    run-cache holds; runs no stage's command."""
    from dvc.exceptions import DvcException
    from dvc.repo import Repo
    from dvc.repo.reproduce import _reproduce_stage

    counts = {"restored": 0, "up to date": 0, "left": 0}
    cache_log = logging.getLogger("dvc.stage.cache")

    def restore_only(stage: Any, **kwargs: Any) -> Any:
        if not stage.cmd or stage.frozen:
            return None
        try:
            if not stage.changed():
                counts["up to date"] += 1
                return None
            stage.save_deps()  # the deps' hashes, which the run-cache key is made of
            level = cache_log.level
            cache_log.setLevel(logging.WARNING)  # its "is cached" line comes once, below
            try:
                stage.repo.stage_cache.restore(stage, dry=True)  # raises unless cached
            finally:
                cache_log.setLevel(level)
        except DvcException:  # no entry, or a dep missing (an upstream stage left)
            counts["left"] += 1
            return None
        ret = _reproduce_stage(stage, **kwargs)  # restores from the run-cache, writes the lock
        counts["restored"] += 1
        return ret

    with Repo(".") as repo:
        repo.reproduce(pipeline, repro_fn=restore_only)
    return counts["restored"], counts["up to date"], counts["left"]


def main(argv: list[str]) -> int:
    missing = [p for p in argv if not Path(p).is_file()]
    if not argv or missing:
        print(
            f"restore_stages: no pipeline file {missing[0]!r}"
            if missing
            else "restore_stages: name at least one dvc.yaml",
            file=sys.stderr,
        )
        return 2
    from dvc.exceptions import DvcException

    for pipeline in argv:
        try:
            restored, current, left = restore(pipeline)
        except DvcException as exc:  # a restore that failed (a checkout, the lock)
            print(f"restore_stages: {pipeline}: {exc}", file=sys.stderr)
            return 1
        print(
            f"{pipeline}: {restored} stage(s) restored from the run-cache, "
            f"{current} up to date, {left} left to run"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
