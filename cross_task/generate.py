"""Write cross_task/dvc.yaml: "Does ranking quality predict RL success?" across the four
tasks (issue 28, item 5; docs/calibration.md).

One stage, ``ranking_vs_rl``: ``repro ranking-vs-rl`` over every calibration task's
results (``../calibration/results/<task>/``: ``summary.json`` and ``ranking/``) and the
snake pipeline's (``../repro/metrics/``: ``ranking.json``, each agent's evaluation, the
untrained control) with the ``params.yaml`` keys it reads. Its deps are exactly those
files and every source file the command can reach (snake_trex.pipeline.deps), so DVC
joins this stage to both pipelines: ``dvc repro`` here runs whatever of either is stale
upstream first. The snake's agents are listed from ``../params.yaml``
(``reward_net.approaches`` x ``policy.agents``), so a change there makes this file stale.
``--check`` writes nothing and exits 1 if the committed file differs from what this
script would write (tests/test_dvc_deps.py runs it).

    python cross_task/generate.py [--check]
"""

from __future__ import annotations

import sys
from pathlib import Path

from snake_trex.config import load_params
from snake_trex.pipeline.calibration_stages import TASKS
from snake_trex.pipeline.deps import command_deps
from snake_trex.pipeline.generated import stages_yaml, write_or_check

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
CALIBRATION = "../calibration/results"
"""The calibration pipeline's results, relative to this directory."""
SNAKE_PARAMS = "../params.yaml"
SNAKE_METRICS = "../repro/metrics"
"""The snake pipeline's params file and metrics directory, relative to this directory."""
SNAKE_KEYS = [
    "env.task",
    "reward_net.approaches",
    "policy.agents",
    "policy.min_distance",
    "policy.log_std_init",
]
"""The snake params the command reads (commands/crosstask.py)."""


def stages() -> dict:
    p = load_params(ROOT / "params.yaml")
    agents = [f"{a}_{i}" for a in p.reward_net.approaches for i in p.policy.agents]
    cmd = (
        "repro ranking-vs-rl "
        + " ".join(f"--task {t}={CALIBRATION}/{t}" for t in TASKS)
        + f" --snake-params {SNAKE_PARAMS} --snake-ranking {SNAKE_METRICS}/ranking.json"
        f" --snake-metrics {SNAKE_METRICS}"
        " --out results/ranking_vs_rl.md --figure results/ranking_vs_rl.png"
    )
    return {
        "ranking_vs_rl": {
            "cmd": cmd,
            "deps": [
                # each task's arms and every file of its ranking/ (each read or refused)
                *(f"{CALIBRATION}/{t}/{f}" for t in TASKS for f in ("summary.json", "ranking")),
                f"{SNAKE_METRICS}/ranking.json",
                f"{SNAKE_METRICS}/control/untrained.json",
                *(f"{SNAKE_METRICS}/policy/{name}.json" for name in agents),
                *command_deps("ranking-vs-rl", HERE),
            ],
            "params": [{SNAKE_PARAMS: SNAKE_KEYS}],
            "outs": [
                {"results/ranking_vs_rl.md": {"cache": False}},
                {"results/ranking_vs_rl.png": {"cache": False}},
            ],
        }
    }


HEADER = """# The cross-task pipeline (issue 28, item 5; docs/calibration.md "Does ranking quality
# predict RL success?"): per arm of HalfCheetah-v5, Hopper-v5, Swimmer-v5 (the calibration
# pipeline's results) and the snake (the main pipeline's), the nets' ranking of the
# extrapolation demonstrations against the fraction of agents passing. Run with
# `make cross-task`: its deps are outs of both pipelines, so `dvc repro` here first runs
# whatever of either is stale (neither pipeline's own `dvc repro` runs this stage).
# Written by cross_task/generate.py: edit that, not this file. Paths are relative to this
# directory. Source deps: every file the stage's `repro` command can reach.
"""


def main(check: bool) -> int:
    files = {HERE / "dvc.yaml": stages_yaml(HEADER, stages())}
    return write_or_check(files, ROOT, "cross_task/generate.py", check)


if __name__ == "__main__":
    sys.exit(main("--check" in sys.argv[1:]))
