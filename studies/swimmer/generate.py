"""Write studies/swimmer/dvc.yaml and params.yaml (issue 28, item 3; docs/calibration.md,
"Study 4 on Swimmer").

params.yaml is ../../calibration/params/swimmer_trex.yaml (study.yaml's ``base``) with
study.yaml's ``scale`` keys; a variant is a DVC experiment that sets keys of it (``-S``,
queue_variants.py). The stages are studies 2 and 3's
(:func:`snake_trex.pipeline.study_files.study_stages`) with D-REX's noise roll-outs of the
last training checkpoint, without the snake's probe, and with the declared ``swims``
criterion in the summary stage. ``--check`` writes nothing and exits 1 if a committed
file differs from what this script writes (tests/test_dvc_deps.py runs it).

    python studies/swimmer/generate.py [--check]
"""

from __future__ import annotations

import sys
from pathlib import Path

from snake_trex.pipeline.generated import write_or_check
from snake_trex.pipeline.study_files import study_pipeline_files

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

HEADER = """# Study 4 (issue 28, item 3; docs/calibration.md, "Study 4 on Swimmer"): T-REX's recipe
# on Swimmer-v5 (the calibration's swimmer_trex.yaml, 3 nets, 3 agents, the controls on the
# same seeds) with D-REX's noise roll-outs of the last training checkpoint for the reward
# nets, and the declared criterion (swims). One variant = one DVC experiment
# (`make study STUDY=swimmer`); the declaration is study.yaml.
# Written by studies/swimmer/generate.py: edit that, not this file. Paths are relative
# to this directory. Source deps: every file a stage's `repro` command can reach.
"""


def main(check: bool) -> int:
    files = study_pipeline_files(
        HERE,
        ROOT,
        HEADER,
        noise_demonstrations=True,
        probe=False,  # the probe's fixed behaviours are the snake's
        noise_from_training=True,
    )
    return write_or_check(files, ROOT, "studies/swimmer/generate.py", check)


if __name__ == "__main__":
    sys.exit(main("--check" in sys.argv[1:]))
