"""The stages of one calibration setting on one task, and of a task's report
(docs/calibration.md): calibration/generate.py and studies/calibration_switches/generate.py
write them, each in its own directory, the switch study on the calibration's
demonstrations.

A setting (a params file) runs four stages: its reward nets (``reward_net_<setting>_<task>``,
one per approach and seed), their ranking of the demonstrations (``ranking_...``), its agents
(``policy_...``, one per approach and agent) and their evaluation (``evaluate_...``). The
source deps come from :func:`snake_trex.pipeline.deps.command_deps`.
"""

# ruff: noqa: E501 (the stage commands are long f-strings, kept whole for reading)

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from snake_trex.pipeline.deps import command_deps

TASKS = ("halfcheetah", "hopper", "swimmer")  # swimmer: issue 28, the snake-like task
"""The calibration pipeline's tasks, in its order (calibration/generate.py); the
cross-task pipeline (cross_task/generate.py) reads each one's results."""


def setting_stages(
    directory: Path,
    task: str,
    setting: str,
    params: str,
    demonstrations: str,
    nets: Mapping[str, list],
    agents: Mapping[str, list],
    ensemble: bool,
) -> dict[str, dict[str, Any]]:
    """The four stages of ``setting`` (params file ``params``) on ``task``, paths relative
    to ``directory``. ``nets`` is the reward nets' matrix (approach, seed), ``agents`` the
    agents' (approach, agent), used as given by both the policy and the evaluation stage;
    with ``ensemble`` every agent trains on the mean of its approach's nets, else agent a
    on net a."""
    t, pfile, demos = task, params, demonstrations

    def deps(cmd: str) -> list[str]:
        return command_deps(cmd, directory)

    if ensemble:  # every agent trains on the ensemble
        net_dep = f"models/{t}/{setting}/reward"
    else:  # agent a: net a
        net_dep = f"models/{t}/{setting}/reward/${{item.approach}}_${{item.agent}}.pt"
    return {
        f"reward_net_{setting}_{t}": {
            "matrix": nets,
            "cmd": f"repro train-reward --params {pfile} --approach ${{item.approach}} --seed ${{item.seed}} "
            f"--demonstrations {demos} "
            f"--out models/{t}/{setting}/reward/${{item.approach}}_${{item.seed}}.pt "
            f"--metrics results/{t}/reward/{setting}/${{item.approach}}_${{item.seed}}.json --no-progress",
            "deps": [demos, *deps("train-reward")],
            "params": [{pfile: ["data", "reward_net"]}],
            "outs": [f"models/{t}/{setting}/reward/${{item.approach}}_${{item.seed}}.pt"],
            "metrics": [
                {
                    f"results/{t}/reward/{setting}/${{item.approach}}_${{item.seed}}.json": {
                        "cache": False
                    }
                }
            ],
        },
        f"ranking_{setting}_{t}": {
            "cmd": f"repro evaluate-ranking --params {pfile} --demonstrations {demos} "
            f"--reward-dir models/{t}/{setting}/reward --out results/{t}/ranking/{setting}.json",
            "deps": [demos, f"models/{t}/{setting}/reward", *deps("evaluate-ranking")],
            "params": [{pfile: ["data", "reward_net", "evaluation"]}],
            "metrics": [{f"results/{t}/ranking/{setting}.json": {"cache": False}}],
        },
        f"policy_{setting}_{t}": {
            "matrix": agents,
            "cmd": f"repro train-policy --params {pfile} --approach ${{item.approach}} --agent ${{item.agent}} "
            f"--reward-dir models/{t}/{setting}/reward --demonstrations {demos} "
            f"--out models/{t}/{setting}/policy --no-progress",
            "deps": [net_dep, *deps("train-policy")],
            "params": [{pfile: ["env", "data", "rollout", "reward_net", "policy", "relabel"]}],
            "outs": [f"models/{t}/{setting}/policy/${{item.approach}}_${{item.agent}}"],
        },
        f"evaluate_{setting}_{t}": {
            "matrix": agents,
            "cmd": f"repro evaluate-policy --params {pfile} --policy models/{t}/{setting}/policy/${{item.approach}}_${{item.agent}} "
            f"--out results/{t}/metrics/{setting}/${{item.approach}}_${{item.agent}}.json "
            f"--curve results/{t}/curves/{setting}/${{item.approach}}_${{item.agent}}.tsv",
            "deps": [
                f"models/{t}/{setting}/policy/${{item.approach}}_${{item.agent}}",
                *deps("evaluate-policy"),
            ],
            "params": [{pfile: ["env", "rollout", "policy"]}],
            "metrics": [
                {
                    f"results/{t}/metrics/{setting}/${{item.approach}}_${{item.agent}}.json": {
                        "cache": False
                    }
                }
            ],
            "plots": [
                {
                    f"results/{t}/curves/{setting}/${{item.approach}}_${{item.agent}}.tsv": {
                        "cache": False,
                        "x": "timestep",
                        "y": "ground_truth_return",
                    }
                }
            ],
        },
    }


def report_stage(
    directory: Path,
    task: str,
    base: str,
    settings: Sequence[tuple[str, str]],
    params: list,
    references: str | None = None,
) -> dict[str, Any]:
    """The stage ``report_<task>``: ``repro calibration-report`` of the task's ``settings``
    (name, params file) with the report's params ``base``, its DVC ``params`` as given;
    with ``references`` the demonstrations' summary and the controls are read from that
    directory (another pipeline's results of the task)."""
    t = task
    declared = " ".join(f"--setting {s}={p}" for s, p in settings)
    refs, read = "", []
    if references is not None:
        refs = f"--references {references} "
        read = [f"{references}/metrics/demonstrations.json", f"{references}/metrics/control"]
    return {
        "cmd": f"repro calibration-report --results results --task {t} --params {base} {declared} "
        f"{refs}--out-dir results/{t}",
        "deps": [
            f"results/{t}/metrics",
            f"results/{t}/curves",
            f"results/{t}/ranking",
            *read,
            *command_deps("calibration-report", directory),
        ],
        "params": params,
        "outs": [
            {f"results/{t}/agents.csv": {"cache": False}},
            {f"results/{t}/agents.png": {"cache": False}},
            {f"results/{t}/profiles.png": {"cache": False}},
            {f"results/{t}/section.md": {"cache": False}},
        ],
        "metrics": [{f"results/{t}/summary.json": {"cache": False}}],
    }
