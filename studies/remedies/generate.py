"""Write studies/remedies/dvc.yaml and params.yaml (issue 20, docs/rl.md "Study 3").

Study 2's pipeline (:func:`snake_trex.pipeline.study_files.study_stages`) with D-REX's
noise roll-outs handed to every reward net. ``--check`` writes nothing and exits 1 if a
committed file differs from what this script writes (tests/test_dvc_deps.py runs it).

    python studies/remedies/generate.py [--check]
"""

from __future__ import annotations

import sys
from pathlib import Path

from snake_trex.pipeline.generated import write_or_check
from snake_trex.pipeline.study_files import study_pipeline_files

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

HEADER = """# Study 3 of the learned-reward RL (issue 20, docs/rl.md "Study 3"): study 2's
# pipeline (the Pair chain at the thesis' scale, the controls on the same seeds, the
# declared criterion) with D-REX's noise roll-outs for the reward nets. One variant = one
# DVC experiment (`make study STUDY=remedies`); the declaration is study.yaml.
# Written by studies/remedies/generate.py: edit that, not this file. Paths are relative
# to this directory. Source deps: every file a stage's `repro` command can reach.
"""


def main(check: bool) -> int:
    files = study_pipeline_files(HERE, ROOT, HEADER, noise_demonstrations=True)
    return write_or_check(files, ROOT, "studies/remedies/generate.py", check)


if __name__ == "__main__":
    sys.exit(main("--check" in sys.argv[1:]))
