"""Queue the variants of studies/paper_scale/study.yaml as DVC experiments (issue 20), the first
step of `make study` (:mod:`snake_trex.pipeline.study_queue`; then `repro study-prewarm`).

    python studies/paper_scale/queue_variants.py [--dry-run] [--stage-b] [VARIANT ...]
"""

import sys
from pathlib import Path

from snake_trex.pipeline.study_queue import main

if __name__ == "__main__":
    sys.exit(main(Path(__file__).resolve().parent, sys.argv[1:]))
