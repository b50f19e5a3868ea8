"""Write studies/swimmer_on_snake/dvc.yaml and params.yaml (issue 28, item 4; docs/rl.md,
"Study 5").

params.yaml is ../../params.yaml (study.yaml's ``base``) with study.yaml's ``scale`` keys:
T-REX's recipe on the snake. The stages are study 4's
(:func:`snake_trex.pipeline.study_files.study_stages`: D-REX's noise roll-outs of the last
training checkpoint) with the snake's probe and study 2's ``walks`` criterion.
``--check`` writes nothing and exits 1 if a committed file differs from what this script
writes (tests/test_dvc_deps.py runs it).

    python studies/swimmer_on_snake/generate.py [--check]
"""

from __future__ import annotations

import sys
from pathlib import Path

from snake_trex.pipeline.generated import write_or_check
from snake_trex.pipeline.study_files import study_pipeline_files

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

HEADER = """# Study 5 (issue 28, item 4; docs/rl.md, "Study 5"): study 4's variants on the snake,
# T-REX's recipe (swimmer_trex.yaml's keys) on ../../params.yaml, 3 nets, 3 agents, the
# controls on the same seeds, D-REX's noise roll-outs of the last training checkpoint, the
# snake's probe and study 2's criterion (walks). One variant = one DVC experiment; the
# declaration is study.yaml.
# Written by studies/swimmer_on_snake/generate.py: edit that, not this file. Paths are
# relative to this directory. Source deps: every file a stage's `repro` command can reach.
"""


def main(check: bool) -> int:
    files = study_pipeline_files(
        HERE, ROOT, HEADER, noise_demonstrations=True, noise_from_training=True
    )
    return write_or_check(files, ROOT, "studies/swimmer_on_snake/generate.py", check)


if __name__ == "__main__":
    sys.exit(main("--check" in sys.argv[1:]))
