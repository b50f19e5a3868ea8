"""Write studies/paper_scale/dvc.yaml and params.yaml (issue 20, docs/rl.md "Study 2").

params.yaml is the repository's ../../params.yaml with study.yaml's ``scale`` keys; a
variant is a DVC experiment that sets keys of it (``-S``, queue_variants.py). The stages' source
deps come from snake_trex.pipeline.deps. ``--check`` writes nothing and exits 1 if a
committed file differs from what this script writes (tests/test_dvc_deps.py runs it).

    python studies/paper_scale/generate.py [--check]
"""

# ruff: noqa: E501 (the stage commands are long f-strings, kept whole for reading)

from __future__ import annotations

import sys
from pathlib import Path

import yaml

from snake_trex.config import merge_overrides, parse_params
from snake_trex.io import read_yaml
from snake_trex.pipeline.deps import command_deps
from snake_trex.pipeline.generated import stages_yaml, write_or_check
from snake_trex.rl.ppo_config import PPOConfig

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]

# PPO's settings (snake_trex.rl.ppo_config.PPOConfig) plus what the control stage reads:
# the ground-truth yardstick re-runs only where a variant changes one of these.
CONTROL_POLICY_KEYS = [*PPOConfig.model_fields, "agents", "normalize_reward"]


def deps(cmd: str) -> list[str]:
    return command_deps(cmd, HERE)


def _evaluate(policy: str, name: str) -> dict:
    return {
        "cmd": f"repro evaluate-policy --policy {policy} --out metrics/{name}.json --curve curves/{name}.tsv",
        "deps": [policy, *deps("evaluate-policy")],
        "params": [
            "env",
            "rollout",
            "policy.min_distance",
            "policy.evaluation_seeds",
            "policy.table_protocol",
        ],
        "metrics": [{f"metrics/{name}.json": {"cache": False}}],
        "plots": [
            {f"curves/{name}.tsv": {"cache": False, "x": "timestep", "y": "ground_truth_return"}}
        ],
    }


def stages() -> dict:
    out: dict = {
        "demonstrate": {
            "cmd": "repro demonstrate --out data/checkpoints --no-progress",
            "deps": deps("demonstrate"),
            "params": ["env", "demonstrator"],
            "outs": ["data/checkpoints"],
        },
        "rollout": {
            "cmd": "repro rollout --checkpoints data/checkpoints --out data/demonstrations.npz "
            "--summary metrics/demonstrations.json --curve curves/demonstrator.tsv --no-progress",
            "deps": ["data/checkpoints", *deps("rollout")],
            "params": ["env", "rollout"],
            # the curve as a plot, not an uncached out: DVC keeps no run-cache entry for a
            # stage with an uncached plain out, and would roll out again for every variant
            "outs": ["data/demonstrations.npz"],
            "metrics": [{"metrics/demonstrations.json": {"cache": False}}],
            "plots": [{"curves/demonstrator.tsv": {"cache": False}}],
        },
        "reward_net": {
            "matrix": {"approach": "${reward_net.approaches}", "seed": "${reward_net.seeds}"},
            "cmd": "repro train-reward --approach ${item.approach} --seed ${item.seed} "
            "--demonstrations data/demonstrations.npz --out models/reward/${item.approach}_${item.seed}.pt "
            "--metrics metrics/reward/${item.approach}_${item.seed}.json --no-progress",
            "deps": ["data/demonstrations.npz", *deps("train-reward")],
            "params": ["data", "reward_net"],
            "outs": ["models/reward/${item.approach}_${item.seed}.pt"],
            "metrics": [{"metrics/reward/${item.approach}_${item.seed}.json": {"cache": False}}],
        },
        "ranking": {
            "cmd": "repro evaluate-ranking --demonstrations data/demonstrations.npz "
            "--reward-dir models/reward --out metrics/ranking.json",
            "deps": ["data/demonstrations.npz", "models/reward", *deps("evaluate-ranking")],
            "params": ["data", "reward_net", "evaluation"],
            "metrics": [{"metrics/ranking.json": {"cache": False}}],
        },
        "policy": {
            "matrix": {"approach": "${reward_net.approaches}", "agent": "${policy.agents}"},
            "cmd": "repro train-policy --approach ${item.approach} --agent ${item.agent} "
            "--reward-dir models/reward --demonstrations data/demonstrations.npz --out models/policy --no-progress",
            "deps": ["models/reward", "data/demonstrations.npz", *deps("train-policy")],
            "params": [
                "env",
                "data",
                "rollout.target_velocity",
                "rollout.steps",
                "reward_net",
                "policy",
                "relabel",
            ],
            "outs": ["models/policy/${item.approach}_${item.agent}"],
        },
        "evaluate_policy": {
            "matrix": {"approach": "${reward_net.approaches}", "agent": "${policy.agents}"},
            **_evaluate(
                "models/policy/${item.approach}_${item.agent}",
                "policy/${item.approach}_${item.agent}",
            ),
        },
        "control": {
            "matrix": {"kind": "${controls.kinds}", "agent": "${policy.agents}"},
            "cmd": "repro train-control --kind ${item.kind} --seed ${item.agent} "
            "--out models/control/${item.agent} --no-progress",
            "deps": deps("train-control"),
            "params": [
                "env",
                "rollout.target_velocity",
                *(f"policy.{k}" for k in CONTROL_POLICY_KEYS),
                "controls",
            ],
            "outs": ["models/control/${item.agent}/${item.kind}"],
        },
        "evaluate_control": {
            "matrix": {"kind": "${controls.kinds}", "agent": "${policy.agents}"},
            **_evaluate(
                "models/control/${item.agent}/${item.kind}", "control/${item.kind}_${item.agent}"
            ),
        },
        "probe": {
            "cmd": "repro probe --demonstrations data/demonstrations.npz --reward-dir models/reward "
            "--policy-dir models/policy --out probe/probe.csv --attribution probe/attribution.csv",
            "deps": ["data/demonstrations.npz", "models/reward", "models/policy", *deps("probe")],
            "params": ["env", "rollout", "data", "reward_net", "policy"],
            "outs": [
                {"probe/probe.csv": {"cache": False}},
                {"probe/attribution.csv": {"cache": False}},
            ],
        },
        "summary": {
            "cmd": f"repro study-summary --metrics metrics --curves curves --out metrics/{SUMMARY}",
            "deps": [
                "metrics/policy",
                "metrics/control",
                "curves/policy",
                "curves/control",
                *deps("study-summary"),
            ],
            "params": ["reward_net.approaches", "policy.agents", "policy.min_distance"],
            "metrics": [{f"metrics/{SUMMARY}": {"cache": False}}],
        },
    }
    return out


SUMMARY = "summary.json"

HEADER = """# Study 2 of the learned-reward RL (issue 20, docs/rl.md "Study 2"): the snake
# pipeline's Pair chain at the thesis' scale, with the ground-truth and untrained controls
# on the same seeds and the declared criterion (summary). One variant = one DVC experiment
# (`make study`); the declaration is study.yaml.
# Written by studies/paper_scale/generate.py: edit that, not this file. Paths are relative
# to this directory. Source deps: every file a stage's `repro` command can reach.
"""

PARAMS_HEADER = """# The study's baseline: ../../params.yaml with study.yaml's `scale` keys.
# Written by studies/paper_scale/generate.py; do not edit. Variants set keys of it with
# `dvc exp run -S` (queue_variants.py), never by editing this file.
"""


def study_params() -> str:
    declaration = read_yaml(HERE / "study.yaml", mapping=True)
    data = merge_overrides(read_yaml(ROOT / "params.yaml", mapping=True), declaration["scale"])
    parse_params(data, "params.yaml + study.yaml scale")
    return PARAMS_HEADER + yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


def main(check: bool) -> int:
    files = {HERE / "dvc.yaml": stages_yaml(HEADER, stages()), HERE / "params.yaml": study_params()}
    return write_or_check(files, ROOT, "studies/paper_scale/generate.py", check)


if __name__ == "__main__":
    sys.exit(main("--check" in sys.argv[1:]))
