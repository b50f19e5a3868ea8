"""Queue the variants of studies/swimmer_on_snake/study.yaml as DVC experiments (issue 28,
item 4: only those study 4 carried, with `observation` beside them; study.yaml's
`only_named`), the first step of `make study` (:mod:`snake_trex.pipeline.study_queue`;
then `repro study-prewarm`).

    python studies/swimmer_on_snake/queue_variants.py [--dry-run] VARIANT ...
"""

import sys
from pathlib import Path

from snake_trex.pipeline.study_queue import main

if __name__ == "__main__":
    sys.exit(main(Path(__file__).resolve().parent, sys.argv[1:]))
