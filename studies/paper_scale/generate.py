"""Write studies/paper_scale/dvc.yaml and params.yaml (issue 20, docs/rl.md "Study 2").

params.yaml is the repository's ../../params.yaml with study.yaml's ``scale`` keys; a
variant is a DVC experiment that sets keys of it (``-S``, queue_variants.py). The stages
are :func:`snake_trex.pipeline.study_files.study_stages`. ``--check`` writes nothing and
exits 1 if a committed file differs from what this script writes (tests/test_dvc_deps.py
runs it).

    python studies/paper_scale/generate.py [--check]
"""

from __future__ import annotations

import sys
from pathlib import Path

from snake_trex.pipeline.generated import write_or_check
from snake_trex.pipeline.study_files import study_pipeline_files

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

HEADER = """# Study 2 of the learned-reward RL (issue 20, docs/rl.md "Study 2"): the snake
# pipeline's Pair chain at the thesis' scale, with the ground-truth and untrained controls
# on the same seeds and the declared criterion (summary). One variant = one DVC experiment
# (`make study`); the declaration is study.yaml.
# Written by studies/paper_scale/generate.py: edit that, not this file. Paths are relative
# to this directory. Source deps: every file a stage's `repro` command can reach.
"""


def main(check: bool) -> int:
    files = study_pipeline_files(HERE, ROOT, HEADER)
    return write_or_check(files, ROOT, "studies/paper_scale/generate.py", check)


if __name__ == "__main__":
    sys.exit(main("--check" in sys.argv[1:]))
