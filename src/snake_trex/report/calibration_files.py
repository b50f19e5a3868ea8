"""The calibration report's I/O: one task's metric files read into
:class:`~snake_trex.report.calibration_summary.TaskInputs` (for
:mod:`~snake_trex.report.calibration`).

Every problem raises :class:`~snake_trex.io.FileProblem` naming the file: a missing
directory or file, malformed JSON, a metrics file of an unexpected shape.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from snake_trex.io import FileProblem
from snake_trex.report.calibration_summary import (
    OPTIONAL_RANKING_KEYS,
    AgentMetrics,
    ControlMetrics,
    TaskInputs,
    setting_key,
)

SUMMARY_KEYS = (
    "distance_mean",
    "distance_std",
    "ground_truth_return_mean",
    "ground_truth_return_std",
)
"""Keys every protocol summary of an evaluate-policy file must hold (numbers)."""

PROTOCOLS = ("mean_action", "sampled")


def read_json_file(path: Path) -> Any:
    """Parsed JSON of ``path``; :class:`FileProblem` if missing or not JSON."""
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FileProblem(path, "file is missing") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise FileProblem(path, f"not readable JSON ({err})") from None


def json_number(value: Any, path: Path, key: str) -> float:
    """``value`` as a finite number, or :class:`FileProblem` naming ``key`` in ``path``."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise FileProblem(path, f"{key}: expected a finite number, got {value!r}")
    return float(value)


def _numbers(data: Mapping[str, Any], key: str, path: Path) -> list[float]:
    values = data.get(key)
    if not isinstance(values, list):
        raise FileProblem(path, f"{key}: expected a list of numbers")
    return [json_number(v, path, f"{key}[{i}]") for i, v in enumerate(values)]


def json_mapping(value: Any, path: Path, key: str) -> Mapping[str, Any]:
    """``value`` as a JSON object, or :class:`FileProblem` naming ``key`` in ``path``."""
    if not isinstance(value, dict):
        raise FileProblem(path, f"{key}: expected an object, got {type(value).__name__}")
    return value


def _protocol_summaries(data: Any, path: Path) -> dict[str, dict[str, float]]:
    """The ``mean_action`` and ``sampled`` summaries of an evaluate-policy file."""
    protocols = json_mapping(json_mapping(data, path, "<root>").get("protocols"), path, "protocols")
    out = {}
    for name in PROTOCOLS:
        where = f"protocols.{name}.summary"
        proto = json_mapping(protocols.get(name), path, f"protocols.{name}")
        summary = json_mapping(proto.get("summary"), path, where)
        out[name] = {k: json_number(summary.get(k), path, f"{where}.{k}") for k in SUMMARY_KEYS}
    return out


def load_demonstrations(path: Path) -> tuple[list[float], list[float]]:
    """Timesteps and true returns of a ``rollout --summary`` file."""
    data = json_mapping(read_json_file(path), path, "<root>")
    timesteps = _numbers(data, "timestep", path)
    returns = _numbers(data, "return", path)
    if len(timesteps) != len(returns):
        raise FileProblem(path, f"{len(timesteps)} timesteps but {len(returns)} returns")
    return timesteps, returns


def load_agent(path: Path, setting: str) -> AgentMetrics:
    """One agent's evaluate-policy file; its name must be ``<approach>_<agent>.json``."""
    data = read_json_file(path)
    summaries = _protocol_summaries(data, path)
    approach, agent = data.get("approach"), data.get("agent")
    if not isinstance(approach, str) or not approach:
        raise FileProblem(path, f"approach: expected a name, got {approach!r}")
    if isinstance(agent, bool) or not isinstance(agent, int):
        raise FileProblem(path, f"agent: expected an integer, got {agent!r}")
    if path.stem != f"{approach}_{agent}":
        raise FileProblem(path, f"holds agent {approach}_{agent}, not {path.stem}")
    return AgentMetrics(setting, approach, agent, summaries["mean_action"], summaries["sampled"])


def load_control(path: Path) -> ControlMetrics:
    """One control's evaluate-policy file; its name must be ``<kind>.json``."""
    data = read_json_file(path)
    summaries = _protocol_summaries(data, path)
    kind = data.get("control")
    if kind != path.stem:
        raise FileProblem(path, f"control: expected {path.stem!r}, got {kind!r}")
    return ControlMetrics(kind, summaries["mean_action"], summaries["sampled"])


def load_learned_return(path: Path) -> list[float]:
    """The ``learned_return`` column of a learning curve (:mod:`snake_trex.rl.curves`)."""
    from snake_trex.rl.curves import read_curve

    if not path.is_file():
        raise FileProblem(path, "file is missing")
    try:
        return [float(v) for v in read_curve(path)["learned_return"]]
    except ValueError as err:
        message = str(err)
        prefix = f"{path}: "
        raise FileProblem(
            path, message[len(prefix) :] if message.startswith(prefix) else message
        ) from None


def _directory(path: Path) -> Path:
    if not path.is_dir():
        raise FileProblem(path, "directory is missing")
    return path


def load_task(
    results: Path,
    task: str,
    expected: Mapping[str, Sequence[tuple[str, int]]],
    references: Path | None = None,
) -> TaskInputs:
    """Read ``<results>/<task>/``: every declared setting's agents and curves, its ranking
    files, and from ``references`` (a task's results directory; default the same) the
    demonstrations and controls.

    ``expected`` maps each declared setting to its agents, ``(approach, agent)``. An agent
    whose metrics file is absent has not run (no error: the report names it); a present
    file must be declared, and its curve must be there too. A setting directory of
    ``metrics/`` or a ranking file of no declared setting is refused by name.
    """
    root = _directory(results / task)
    base = _directory(references) if references is not None else root
    metrics = _directory(root / "metrics")
    timesteps, returns = load_demonstrations(base / "metrics" / "demonstrations.json")
    for path in sorted(metrics.iterdir(), key=lambda p: p.name):
        if path.is_dir() and path.name != "control" and path.name not in expected:
            raise FileProblem(path, "results of a setting not declared (--setting)")
    agents: list[AgentMetrics] = []
    learned: dict[tuple[str, str, int], list[float]] = {}
    for setting in sorted(expected, key=setting_key):
        wanted = {f"{a}_{i}" for a, i in expected[setting]}
        folder = metrics / setting
        files = sorted(folder.glob("*.json")) if folder.is_dir() else []
        for path in files:
            if path.stem not in wanted:
                raise FileProblem(
                    path, f"not an agent of setting {setting!r} (its params' approaches x agents)"
                )
            a = load_agent(path, setting)
            agents.append(a)
            curve = root / "curves" / setting / f"{path.stem}.tsv"
            learned[(setting, a.approach, a.agent)] = load_learned_return(curve)
    control_dir = _directory(base / "metrics" / "control")
    controls = {c.kind: c for c in map(load_control, sorted(control_dir.glob("*.json")))}
    if "untrained" not in controls:
        raise FileProblem(control_dir / "untrained.json", "file is missing")
    rankings = {}
    for path in sorted((root / "ranking").glob("*.json")):
        if path.stem not in expected:
            raise FileProblem(path, "ranking of a setting not declared (--setting)")
        rankings[path.stem] = load_ranking(path)
    return TaskInputs(timesteps, returns, agents, learned, controls, rankings)


def load_ranking(path: Path) -> dict[str, list[Mapping[str, Any]]]:
    """``evaluate-ranking``'s file: approach -> one record per net (seeds in order)."""
    data = json_mapping(read_json_file(path), path, "<root>")
    nets = json_mapping(data.get("nets"), path, "nets")
    out: dict[str, list[Mapping[str, Any]]] = {}
    for approach, seeds in sorted(nets.items()):
        records = json_mapping(seeds, path, f"nets.{approach}")
        out[approach] = []
        for seed in sorted(records, key=lambda s: (len(s), s)):
            record = json_mapping(records[seed], path, f"nets.{approach}.{seed}")
            for key in ("spearman_train", "spearman_test"):
                json_number(record.get(key), path, f"nets.{approach}.{seed}.{key}")
            for key in OPTIONAL_RANKING_KEYS:  # absent from files written before them
                if key in record:
                    json_number(record[key], path, f"nets.{approach}.{seed}.{key}")
            g = record.get("predicted_returns")
            if not isinstance(g, list) or not all(isinstance(x, int | float) for x in g):
                raise FileProblem(path, f"nets.{approach}.{seed}.predicted_returns: not numbers")
            out[approach].append(record)
    return out
