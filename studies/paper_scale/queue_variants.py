"""Queue the variants of studies/paper_scale/study.yaml as DVC experiments (issue 20).

    python studies/paper_scale/queue_variants.py [--dry-run] [--stage-b] [VARIANT ...]

then `dvc queue start --jobs 2` (:mod:`snake_trex.pipeline.study_queue`).
"""

from __future__ import annotations

import sys
from pathlib import Path

from snake_trex.pipeline import study_queue

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def queue_commands(declaration: dict, names: list[str], stage_b: bool) -> list[list[str]]:
    """One ``dvc exp run --queue`` per variant of this study."""
    return study_queue.queue_commands(declaration, names, stage_b, HERE.relative_to(ROOT))


def main(argv: list[str]) -> int:
    return study_queue.main(HERE, ROOT, argv)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
