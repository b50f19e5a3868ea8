"""Queue the variants of studies/swimmer/study.yaml as DVC experiments (issue 28), then run
`dvc queue start --jobs 2` (:mod:`snake_trex.pipeline.study_queue`).

    python studies/swimmer/queue_variants.py [--dry-run] [VARIANT ...]
"""

import sys
from pathlib import Path

from snake_trex.pipeline.study_queue import main

if __name__ == "__main__":
    sys.exit(main(Path(__file__).resolve().parent, sys.argv[1:]))
