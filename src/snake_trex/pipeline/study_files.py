"""A study's DVC pipeline and params file (issue 20: studies/paper_scale/, studies/remedies/).

Both studies run the snake pipeline's chain (demonstrator, roll-outs, reward nets, agents,
the untrained and ground-truth controls on the agents' seeds, the probe and the declared
criterion's summary) in a directory of their own. A study's ``params.yaml`` is the
repository's params.yaml with its declaration's ``scale`` keys; a variant is a DVC
experiment setting keys of it (:mod:`snake_trex.pipeline.study_queue`). With
``noise_demonstrations`` the pipeline also rolls out D-REX's noise demonstrations
(``repro rollout-noise``) and hands them to every reward net (read only where
``reward_net.demonstrations`` is noise or mixed). The stages' source deps come from
:func:`snake_trex.pipeline.deps.command_deps`.
"""

# ruff: noqa: E501 (the stage commands are long f-strings, kept whole for reading)

from __future__ import annotations

from pathlib import Path

import yaml

from snake_trex.config import merge_overrides, parse_params
from snake_trex.io import read_yaml
from snake_trex.pipeline.deps import command_deps
from snake_trex.rl.ppo_config import PPOConfig

SUMMARY = "summary.json"
NOISE_DEMOS = "data/noise_demonstrations.npz"

# PPO's settings (snake_trex.rl.ppo_config.PPOConfig) plus what the control stage reads:
# the ground-truth yardstick re-runs only where a variant changes one of these.
CONTROL_POLICY_KEYS = [*PPOConfig.model_fields, "agents", "normalize_reward"]


def _evaluate(deps, policy: str, name: str) -> dict:  # type: ignore[no-untyped-def]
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


def study_stages(study_dir: Path, noise_demonstrations: bool = False) -> dict:
    """The stages of a study's dvc.yaml in ``study_dir`` (paths relative to it)."""

    def deps(cmd: str) -> list[str]:
        return command_deps(cmd, study_dir)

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
                deps,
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
                deps,
                "models/control/${item.agent}/${item.kind}",
                "control/${item.kind}_${item.agent}",
            ),
        },
        "probe": {
            "cmd": "repro probe --demonstrations data/demonstrations.npz --reward-dir models/reward "
            "--policy-dir models/policy --out probe/probe.csv --attribution probe/attribution.csv",
            "deps": ["data/demonstrations.npz", "models/reward", "models/policy", *deps("probe")],
            "params": ["env", "rollout", "data", "reward_net", "policy"],
            # plots, not uncached outs: DVC keeps no run-cache entry for a stage with an
            # uncached plain out, so a second clone would probe again
            "plots": [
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
    if noise_demonstrations:
        out = _with_noise_demonstrations(out, deps)
    return out


def _with_noise_demonstrations(stages: dict, deps) -> dict:  # type: ignore[no-untyped-def]
    """``stages`` with D-REX's noise roll-outs after the roll-out stage, passed to the nets."""
    out: dict = {}
    for name, stage in stages.items():
        if name == "reward_net":
            stage = {
                **stage,
                "cmd": stage["cmd"].replace(
                    "--demonstrations data/demonstrations.npz",
                    f"--demonstrations data/demonstrations.npz --noise-demonstrations {NOISE_DEMOS}",
                ),
                "deps": [stage["deps"][0], NOISE_DEMOS, *stage["deps"][1:]],
            }
        out[name] = stage
        if name == "rollout":
            out["noise_rollout"] = {
                "cmd": f"repro rollout-noise --checkpoints data/checkpoints --out {NOISE_DEMOS} "
                "--summary metrics/noise_demonstrations.json --no-progress",
                "deps": ["data/checkpoints", *deps("rollout-noise")],
                "params": ["env", "rollout", "noise_rollout"],
                "outs": [NOISE_DEMOS],
                "metrics": [{"metrics/noise_demonstrations.json": {"cache": False}}],
            }
    return out


def study_params(study_dir: Path, root: Path) -> str:
    """The study's params.yaml text: ``root``'s params.yaml with the declaration's ``scale``."""
    declaration = read_yaml(study_dir / "study.yaml", mapping=True)
    data = merge_overrides(read_yaml(root / "params.yaml", mapping=True), declaration["scale"])
    parse_params(data, "params.yaml + study.yaml scale")
    rel = study_dir.relative_to(root)
    header = f"""# The study's baseline: ../../params.yaml with study.yaml's `scale` keys.
# Written by {rel}/generate.py; do not edit. Variants set keys of it with
# `dvc exp run -S` (queue_variants.py), never by editing this file.
"""
    return header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
