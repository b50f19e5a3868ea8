"""Queue the variants of studies/swimmer_on_snake/study.yaml as DVC experiments (issue 28,
item 4: only those study 4 carried, with `observation` beside them), then run
`dvc queue start --jobs 1` (:mod:`snake_trex.pipeline.study_queue`).

    python studies/swimmer_on_snake/queue_variants.py [--dry-run] VARIANT ...
"""

import sys
from pathlib import Path

from snake_trex.pipeline.study_queue import main

if __name__ == "__main__":
    if not [arg for arg in sys.argv[1:] if not arg.startswith("-")]:
        print("error: name the variants to queue: those study 4 carried, and observation "
              "beside them (docs/rl.md, Study 5)", file=sys.stderr)  # fmt: skip
        sys.exit(2)
    sys.exit(main(Path(__file__).resolve().parent, sys.argv[1:]))
