"""A study's DVC pipeline and params file (issue 20: studies/paper_scale/, studies/remedies/;
issue 28: studies/swimmer/, on a calibration task's params).

Every study runs the pipeline's chain (demonstrator, roll-outs, reward nets, agents,
the untrained and ground-truth controls on the agents' seeds, the snake's probe and the
declared criterion's summary) in a directory of its own. A study's ``params.yaml`` is the
repository's params.yaml (or the file its declaration names as ``base``) with the
declaration's ``scale`` keys; a variant is a DVC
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
from snake_trex.pipeline.generated import stages_yaml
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


def study_stages(
    study_dir: Path,
    noise_demonstrations: bool = False,
    *,
    probe: bool = True,
    noise_from_training: bool = False,
    params: dict | None = None,
) -> dict:
    """The stages of a study's dvc.yaml in ``study_dir`` (paths relative to it).

    The summary stage applies the criterion ``study.yaml`` names (``criterion``,
    :data:`snake_trex.report.study.CRITERIA`); ``swims`` reads the roll-out's summary
    (the best training demonstration). ``probe``: the snake's probe stage (its fixed behaviours are the
    snake's). ``noise_from_training``: D-REX's roll-outs act with the last training
    checkpoint (``--last-training``). ``params``: the study's params data; a tracked key
    it lacks (``rollout.target_velocity`` on a Gymnasium task) is left out of the
    stages' params, which DVC would refuse.
    """
    from snake_trex.report.study import criterion as named_criterion

    chosen = named_criterion(read_yaml(study_dir / "study.yaml", mapping=True).get("criterion"))

    def deps(cmd: str) -> list[str]:
        return command_deps(cmd, study_dir)

    if chosen.name == "swims":  # the threshold: the best training demonstration's return
        threshold = " --demonstrations metrics/demonstrations.json"
        threshold_deps, threshold_param = ["metrics/demonstrations.json"], "data.n_train"
    else:  # walks: the distance the agents must cover
        threshold, threshold_deps, threshold_param = "", [], "policy.min_distance"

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
            "cmd": f"repro study-summary --criterion {chosen.name} --metrics metrics "
            f"--curves curves{threshold} --out metrics/{SUMMARY}",
            "deps": [
                *threshold_deps,
                "metrics/policy",
                "metrics/control",
                "curves/policy",
                "curves/control",
                *deps("study-summary"),
            ],
            "params": ["reward_net.approaches", "policy.agents", threshold_param],
            "metrics": [{f"metrics/{SUMMARY}": {"cache": False}}],
        },
    }
    if not probe:
        del out["probe"]
    if noise_demonstrations:
        out = _with_noise_demonstrations(out, deps, noise_from_training)
    if params is not None:
        for stage in out.values():
            stage["params"] = [k for k in stage["params"] if _has_key(params, k)]
    return out


def _has_key(data: dict, dotted: str) -> bool:
    """Whether ``data`` holds the (dotted) key ``dotted``."""
    node: object = data
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            return False
        node = node[part]
    return True


def _with_noise_demonstrations(stages: dict, deps, from_training: bool = False) -> dict:  # type: ignore[no-untyped-def]
    """``stages`` with D-REX's noise roll-outs after the roll-out stage, passed to the nets
    (of the last training checkpoint with ``from_training``)."""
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
                "--summary metrics/noise_demonstrations.json --no-progress"
                + (" --last-training" if from_training else ""),
                "deps": ["data/checkpoints", *deps("rollout-noise")],
                "params": ["env", "rollout", "noise_rollout"]
                + (["data.n_train"] if from_training else []),
                "outs": [NOISE_DEMOS],
                "metrics": [{"metrics/noise_demonstrations.json": {"cache": False}}],
            }
    return out


def study_data(study_dir: Path, root: Path) -> dict:
    """The study's params: ``root``'s params file the declaration names (``base``; the
    repository's params.yaml where it names none) with its ``scale`` keys, validated
    (:func:`snake_trex.config.parse_params`)."""
    declaration = read_yaml(study_dir / "study.yaml", mapping=True)
    base = declaration.get("base", "params.yaml")
    data = merge_overrides(read_yaml(root / base, mapping=True), declaration["scale"])
    parse_params(data, f"{base} + study.yaml scale")
    return data


def study_params(study_dir: Path, root: Path) -> str:
    """The study's params.yaml text (:func:`study_data`): ``root``'s params.yaml, or the
    calibration task's params file the declaration names, with its ``scale``."""
    data = study_data(study_dir, root)
    base = read_yaml(study_dir / "study.yaml", mapping=True).get("base", "params.yaml")
    rel = study_dir.relative_to(root)
    header = f"""# The study's baseline: ../../{base} with study.yaml's `scale` keys.
# Written by {rel}/generate.py; do not edit. Variants set keys of it with
# `dvc exp run -S` (queue_variants.py), never by editing this file.
"""
    return header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


def study_pipeline_files(
    study_dir: Path, root: Path, header: str, **stage_options: bool
) -> dict[Path, str]:
    """A study's generated files, its ``dvc.yaml`` (``header`` over :func:`study_stages`
    with ``stage_options``) and its ``params.yaml`` (:func:`study_params`), for its
    ``generate.py`` to write or check (:func:`snake_trex.pipeline.generated.write_or_check`)."""
    stages = study_stages(study_dir, params=study_data(study_dir, root), **stage_options)
    return {
        study_dir / "dvc.yaml": stages_yaml(header, stages),
        study_dir / "params.yaml": study_params(study_dir, root),
    }
