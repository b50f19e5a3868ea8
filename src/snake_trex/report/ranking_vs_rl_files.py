"""The I/O of "Does ranking quality predict RL success?" (:mod:`~snake_trex.report.
ranking_vs_rl`): committed result files read into one
:class:`~snake_trex.report.ranking_vs_rl.ArmInputs` per arm.

A calibration task is its results directory: ``summary.json`` (the calibration report's:
its ``question.arms`` hold every declared arm with its agents, the ones not run and the
agents above the best training demonstration per protocol) and every
``ranking/<setting>.json`` (``evaluate-ranking``'s: per approach and net the metrics on
the extrapolation demonstrations). The snake is the main pipeline's ranking file and
evaluations, judged with study 2's walking criterion (:mod:`~snake_trex.report.study`).

Every problem raises :class:`~snake_trex.io.FileProblem` naming the file: a missing file,
malformed JSON, a record of an unexpected shape, an arm with agents not run (never half a
table), a ranking file of no declared setting.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from snake_trex.io import FileProblem
from snake_trex.report.calibration_files import json_mapping, json_number, read_json_file
from snake_trex.report.ranking_vs_rl import ArmInputs, WalkingThreshold

PROTOCOL = "mean_action"
"""The protocol the criterion reads (the goal's and study 2's)."""


@dataclass(frozen=True)
class TaskFiles:
    """What one task contributed: its arms, the files read, the code that ranked."""

    task: str
    arms: tuple[ArmInputs, ...]
    files: tuple[Path, ...]
    commits: tuple[str, ...]
    """``provenance.git_commit`` of its ranking files (sorted, distinct)."""
    walking: WalkingThreshold | None = None
    """The snake's: what its ``walks`` criterion was judged against."""


def _count(value: Any, path: Path, key: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise FileProblem(path, f"{key}: expected a count, got {value!r}")
    return value


def _commit(data: Mapping[str, Any]) -> str | None:
    provenance = data.get("provenance")
    commit = provenance.get("git_commit") if isinstance(provenance, dict) else None
    return commit if isinstance(commit, str) and commit else None


@dataclass(frozen=True)
class NetMetrics:
    """One approach's nets of a ranking file, seed order: test Spearman, NDCG, Kendall."""

    spearman: tuple[float, ...]
    ndcg: tuple[float, ...]
    kendall: tuple[float, ...] | None


def load_test_metrics(path: Path) -> tuple[dict[str, NetMetrics], str | None]:
    """``evaluate-ranking``'s file: approach -> its nets' test metrics, and the commit of
    its provenance. ``spearman_test`` and ``ndcg_test`` are required of every net,
    ``kendall_test`` is taken where every net of the approach holds it."""
    data = json_mapping(read_json_file(path), path, "<root>")
    nets = json_mapping(data.get("nets"), path, "nets")
    out = {}
    for approach, seeds in sorted(nets.items()):
        records = json_mapping(seeds, path, f"nets.{approach}")
        if not records:
            raise FileProblem(path, f"nets.{approach}: no nets")
        values: dict[str, list[float]] = {"spearman": [], "ndcg": [], "kendall": []}
        for seed in sorted(records, key=lambda s: (len(s), s)):
            record = json_mapping(records[seed], path, f"nets.{approach}.{seed}")
            for metric in ("spearman", "ndcg"):
                key = f"{metric}_test"
                values[metric].append(
                    json_number(record.get(key), path, f"nets.{approach}.{seed}.{key}")
                )
            if "kendall_test" in record:
                key = f"nets.{approach}.{seed}.kendall_test"
                values["kendall"].append(json_number(record["kendall_test"], path, key))
        kendall = values["kendall"]
        out[approach] = NetMetrics(
            tuple(values["spearman"]),
            tuple(values["ndcg"]),
            tuple(kendall) if len(kendall) == len(records) else None,
        )
    return out, _commit(data)


def load_calibration_task(task: str, directory: Path) -> TaskFiles:
    """One calibration task's arms from ``<directory>/summary.json`` and every
    ``<directory>/ranking/*.json``: each arm of the summary needs its setting's ranking
    file with the arm's approach, and every ranking file must be of an arm's setting."""
    summary_path = directory / "summary.json"
    summary = json_mapping(read_json_file(summary_path), summary_path, "<root>")
    if summary.get("task") != task:
        raise FileProblem(summary_path, f"task: expected {task!r}, got {summary.get('task')!r}")
    question = summary.get("question")
    if question is None:
        raise FileProblem(
            summary_path, "question: missing (written by a calibration report before issue 27)"
        )
    question = json_mapping(question, summary_path, "question")
    arms = question.get("arms")
    if not isinstance(arms, list) or not arms:
        raise FileProblem(summary_path, "question.arms: expected a list of arms")
    outcomes: list[tuple[str, str, int, int]] = []
    for i, arm in enumerate(arms):
        arm = json_mapping(arm, summary_path, f"question.arms[{i}]")
        setting, approach = arm.get("setting"), arm.get("approach")
        if not isinstance(setting, str) or not isinstance(approach, str):
            raise FileProblem(summary_path, f"question.arms[{i}]: no setting and approach")
        where = f"question.arms[{i}] ({setting}/{approach})"
        agents, not_run = arm.get("agents"), arm.get("not_run")
        if not isinstance(agents, list) or not agents or not isinstance(not_run, list):
            raise FileProblem(summary_path, f"{where}: expected lists agents and not_run")
        if not_run:
            raise FileProblem(
                summary_path,
                f"{where}: agents not run: {', '.join(map(str, not_run))} (no half table)",
            )
        above = json_mapping(
            arm.get("above_best_demonstration"), summary_path, f"{where}.above_best_demonstration"
        )
        n_above = _count(above.get(PROTOCOL), summary_path, f"{where}.above_best_demonstration")
        outcomes.append((setting, approach, len(agents), n_above))
    settings = sorted({s for s, _, _, _ in outcomes})
    ranking_dir = directory / "ranking"
    present = sorted(ranking_dir.glob("*.json")) if ranking_dir.is_dir() else []
    for path in present:
        if path.stem not in settings:
            raise FileProblem(path, f"ranking of a setting {summary_path} does not declare")
    metrics: dict[str, dict[str, NetMetrics]] = {}
    files = [summary_path]
    commits = set()
    for setting in settings:
        path = ranking_dir / f"{setting}.json"
        metrics[setting], commit = load_test_metrics(path)
        files.append(path)
        if commit:
            commits.add(commit)
    out = []
    for setting, approach, n_agents, n_above in outcomes:
        path = ranking_dir / f"{setting}.json"
        if approach not in metrics[setting]:
            raise FileProblem(path, f"nets.{approach}: missing (an arm of {summary_path})")
        if n_above > n_agents:
            raise FileProblem(
                summary_path, f"{setting}/{approach}: {n_above} of {n_agents} agents above"
            )
        m = metrics[setting][approach]
        out.append(
            ArmInputs(
                task=task,
                setting=setting,
                approach=approach,
                spearman=m.spearman,
                ndcg=m.ndcg,
                kendall=m.kendall,
                n_agents=n_agents,
                n_passing=n_above,
                criterion="above_best_demo",
            )
        )
    return TaskFiles(task, tuple(out), tuple(files), tuple(sorted(commits)))


def _mean_action(path: Path) -> Mapping[str, Any]:
    data = json_mapping(read_json_file(path), path, "<root>")
    protocols = json_mapping(data.get("protocols"), path, "protocols")
    return json_mapping(protocols.get(PROTOCOL), path, f"protocols.{PROTOCOL}")


def load_snake(
    ranking: Path,
    metrics: Path,
    approaches: Sequence[str],
    agents: Sequence[int],
    min_distance: float,
    log_std_init: float,
    task: str = "snake",
) -> TaskFiles:
    """The snake's arms (one per approach, setting ``main``): its nets' test metrics from
    ``ranking`` and, from ``metrics`` (the main pipeline's ``repro/metrics``), the agents
    ``policy/<approach>_<agent>.json`` judged by study 2's walking criterion against the
    untrained control ``control/untrained.json`` (its mean-action episodes pooled; it must
    be an untrained control with the agents' initial std ``log_std_init``)."""
    from snake_trex.evaluation.controls import K_STD
    from snake_trex.report.study import pooled_stat, walks

    nets, commit = load_test_metrics(ranking)
    control = metrics / "control" / "untrained.json"
    data = json_mapping(read_json_file(control), control, "<root>")
    if data.get("control") != "untrained":
        raise FileProblem(control, f"control: {data.get('control')!r}, not 'untrained'")
    seed = _count(data.get("agent"), control, "agent")
    if data.get("log_std_init") != log_std_init:
        raise FileProblem(
            control,
            f"log_std_init: {data.get('log_std_init')!r}, not the agents' {log_std_init!r}",
        )
    episodes = _mean_action(control).get("episodes")
    if not isinstance(episodes, list) or not episodes:
        raise FileProblem(control, f"protocols.{PROTOCOL}.episodes: expected a list of episodes")
    for i, e in enumerate(episodes):
        key = f"protocols.{PROTOCOL}.episodes[{i}].ground_truth_return"
        json_number(json_mapping(e, control, key).get("ground_truth_return"), control, key)
    untrained = pooled_stat([data], PROTOCOL)
    threshold = WalkingThreshold(
        min_distance=min_distance,
        control=str(control),
        seed=seed,
        log_std_init=log_std_init,
        n_episodes=len(episodes),
        mean=untrained.mean,
        std=untrained.std,
        k=K_STD,
    )
    files = [ranking, control]
    out = []
    for approach in approaches:
        if approach not in nets:
            raise FileProblem(ranking, f"nets.{approach}: missing (reward_net.approaches)")
        walking = 0
        for agent in agents:
            path = metrics / "policy" / f"{approach}_{agent}.json"
            summary = json_mapping(_mean_action(path).get("summary"), path, "summary")
            row = {
                "distance_mean_action": json_number(
                    summary.get("distance_mean"),
                    path,
                    f"protocols.{PROTOCOL}.summary.distance_mean",
                ),
                "true_return_mean_action": json_number(
                    summary.get("ground_truth_return_mean"),
                    path,
                    f"protocols.{PROTOCOL}.summary.ground_truth_return_mean",
                ),
            }
            walking += walks(row, untrained, min_distance, K_STD)
            files.append(path)
        m = nets[approach]
        out.append(
            ArmInputs(
                task=task,
                setting="main",
                approach=approach,
                spearman=m.spearman,
                ndcg=m.ndcg,
                kendall=m.kendall,
                n_agents=len(agents),
                n_passing=walking,
                criterion="walks",
            )
        )
    return TaskFiles(task, tuple(out), tuple(files), (commit,) if commit else (), threshold)
