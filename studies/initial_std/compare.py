"""The initial std of the thesis' PPO1, decided by the rule of docs/rl.md (issue 29, item 1).

Each candidate is a checkout of this repository whose ``params.yaml`` differs from the
committed one only in ``demonstrator.log_std_init`` and ``policy.log_std_init`` and that
has run the ranking half (``dvc repro ranking``: demonstrator, roll-outs, every net of
every approach, ranking; no agents). For each candidate this script builds the thesis'
tables from its ``repro/metrics/ranking.json`` and ``repro/metrics/demonstrations.json``
on all nets (no agent, so no selection), judges them with ``repro compare-tables``'
own comparison (``paper_tables/tolerances.yaml`` as committed) and computes the rule's
two numbers:

- d: the mean over the four tau cells of tables 5.3 and 5.4 (Mean and Max of the
  training demonstrations' power return and distance) of |regenerated - printed| /
  |printed| (lower is closer);
- c: the number of cells of tables 5.1, 5.2, 5.5, 5.6 and A.4-A.7 judged ``pass``
  (higher is closer).

std 0.37 (``log_std_init: -1``) stays the default only if it is at least as close on
both and strictly closer on one; otherwise, ties included, PPO1's std 1.0 wins.

    python studies/initial_std/compare.py --candidate std_0.37=/path/a \\
        --candidate std_1.0=/path/b --out studies/initial_std/results

Writes ``<out>/decision.json`` and ``<out>/README.md``; exit 2 naming a bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from snake_trex.report.results_page import TABLE_ORDER

ROOT = Path(__file__).resolve().parents[2]

POLICY_TABLES = ("table_5_3", "table_5_4")
RANKING_TABLES: tuple[str, ...] = tuple(t for t in TABLE_ORDER if t not in POLICY_TABLES)
"""The ranking tables whose ``pass`` cells the rule counts (c)."""
TAU_CELLS: tuple[tuple[str, str], ...] = (
    ("table_5_3", "Mean"),
    ("table_5_3", "Max"),
    ("table_5_4", "Mean"),
    ("table_5_4", "Max"),
)
"""The demonstration (tau) cells whose relative error the rule averages (d)."""
DEFAULT_NAME = "std_0.37"
"""The committed default, the candidate that must dominate to stay."""
CHALLENGER = "std_1.0"
"""PPO1's initial std, the winner of every tie."""


@dataclass(frozen=True)
class Closeness:
    """One candidate's two numbers of the rule and the cells behind them."""

    log_std_init: float
    d: float
    c: int
    c_of: int
    tau: dict[str, float]
    tau_printed: dict[str, float]
    ran_at: str = "unknown"


def relative_error_mean(regenerated: Sequence[float], printed: Sequence[float]) -> float:
    """Mean of |regenerated - printed| / |printed| over paired cells (the rule's d)."""
    if len(regenerated) != len(printed) or not printed:
        raise ValueError("d needs the same, non-zero number of regenerated and printed cells")
    return sum(abs(r - p) / abs(p) for r, p in zip(regenerated, printed, strict=True)) / len(
        printed
    )


def decide(default: Closeness, challenger: Closeness) -> str:
    """The winner's name by the declared rule: the default only if it dominates (d not
    higher and c not lower, one of them strictly), the challenger in every other case."""
    not_worse = default.d <= challenger.d and default.c >= challenger.c
    better = default.d < challenger.d or default.c > challenger.c
    return DEFAULT_NAME if not_worse and better else CHALLENGER


def same_but_std(default: Path, challenger: Path) -> None:
    """ValueError unless the two params files differ in the initial stds alone (the rule:
    everything else is ``params.yaml`` on the same code and seeds)."""
    import yaml

    def without_std(path: Path) -> dict:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        for section in ("demonstrator", "policy"):
            data[section].pop("log_std_init")
        return data

    if without_std(default) != without_std(challenger):
        raise ValueError(f"{default} and {challenger} differ in more than log_std_init")


def candidate_closeness(checkout: Path) -> Closeness:
    """Build the candidate's tables on all nets and judge them with the audit's comparison."""
    from snake_trex.audit.compare import run_comparison
    from snake_trex.config import load_params
    from snake_trex.report.builders import (
        DemonstrationStats,
        build_policy_tables,
        build_ranking_tables,
    )
    from snake_trex.report.tables import write_table

    def read(name: str) -> Any:
        return json.loads((checkout / "repro/metrics" / name).read_text(encoding="utf-8"))

    p = load_params(checkout / "params.yaml")
    if p.demonstrator.log_std_init != p.policy.log_std_init:
        raise ValueError(f"{checkout}/params.yaml: demonstrator and policy log_std_init differ")
    demos = DemonstrationStats.from_summary(read("demonstrations.json"), p.data.n_train)
    # no agent ran: tables 5.3 and 5.4 hold the demonstrations' (tau) cells, each
    # approach's one agent row left out (None), as build_policy_tables leaves out an agent
    no_agents: dict[str, list[tuple[float, float] | None]] = {
        a: [None] for a in p.reward_net.approaches
    }
    ranking = read("ranking.json")
    tables = [
        *build_ranking_tables(ranking),
        *build_policy_tables(
            no_agents, demos.distance_mean, demos.distance_max, demos.power_mean, demos.power_max
        ),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for table in tables:
            write_table(table, Path(tmp) / f"{table.name}.csv")
        report = run_comparison(
            ROOT / "paper_tables",
            tmp,
            ROOT / "paper_tables/tolerances.yaml",
            ROOT / "paper_tables/claims.yaml",
        )
    judged = [cell for cell in report.cells if cell.table in RANKING_TABLES]
    tau: dict[str, float] = {}
    printed: dict[str, float] = {}
    for cell in report.cells:
        if (cell.table, cell.row) in TAU_CELLS and cell.column == "tau":
            if cell.regenerated is None or cell.printed is None:
                raise ValueError(f"{checkout}: {cell.table} tau {cell.row} is missing")
            tau[f"{cell.table} {cell.row}"] = cell.regenerated
            printed[f"{cell.table} {cell.row}"] = cell.printed
    if len(tau) != len(TAU_CELLS):
        raise ValueError(f"{checkout}: found {sorted(tau)} of the four tau cells")
    keys = sorted(tau)
    return Closeness(
        log_std_init=float(p.policy.log_std_init),
        d=relative_error_mean([tau[k] for k in keys], [printed[k] for k in keys]),
        c=sum(cell.verdict == "pass" for cell in judged),
        c_of=len(judged),
        tau=tau,
        tau_printed=printed,
        ran_at="{git_commit} on {cpu_model}".format(**ranking.get("provenance", {}))
        if {"git_commit", "cpu_model"} <= set(ranking.get("provenance", {}))
        else "unknown",
    )


def page(results: Mapping[str, Closeness], winner: str) -> str:
    """The study's page: both candidates' numbers and the rule's verdict."""
    names = list(results)
    lines = [
        "# The initial std, decided by the declared rule (issue 29, item 1)",
        "",
        "Generated by `studies/initial_std/compare.py` from each candidate's ranking half "
        '(docs/rl.md, "The initial std"); the rule was committed before either run.',
        "",
        "| | " + " | ".join(names) + " | printed |",
        "| --- | " + " | ".join("---" for _ in names) + " | --- |",
        "| log_std_init | " + " | ".join(f"{results[n].log_std_init:g}" for n in names) + " | |",
    ]
    first = results[names[0]]
    for key in sorted(first.tau):
        cells = " | ".join(f"{results[n].tau[key]:.2f}" for n in names)
        lines.append(f"| tau, {key} | {cells} | {first.tau_printed[key]:.2f} |")
    d_cells = " | ".join(f"{results[n].d:.4f}" for n in names)
    c_cells = " | ".join(f"{results[n].c} of {results[n].c_of}" for n in names)
    lines.append(f"| d (mean relative error of the tau cells) | {d_cells} | |")
    lines.append(f"| c (pass cells of 5.1, 5.2, 5.5, 5.6, A.4-A.7) | {c_cells} | |")
    lines += ["", f"**Winner by the rule: {winner}.**", ""]
    lines += [f"- {n}: the ranking stage ran at {results[n].ran_at}" for n in names]
    lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--candidate", action="append", required=True, metavar="NAME=DIR")
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    checkouts: dict[str, Path] = {}
    for text in args.candidate:
        name, sep, directory = text.partition("=")
        if not sep or name not in (DEFAULT_NAME, CHALLENGER):
            print(f"--candidate {text!r}: expected {DEFAULT_NAME}=DIR or {CHALLENGER}=DIR",
                  file=sys.stderr)  # fmt: skip
            return 2
        checkouts[name] = Path(directory)
    if set(checkouts) != {DEFAULT_NAME, CHALLENGER}:
        print(f"--candidate: need both {DEFAULT_NAME} and {CHALLENGER}", file=sys.stderr)
        return 2
    try:
        same_but_std(checkouts[DEFAULT_NAME] / "params.yaml", checkouts[CHALLENGER] / "params.yaml")
        results = {name: candidate_closeness(path) for name, path in checkouts.items()}
    except (OSError, ValueError) as err:
        print(f"error: {str(err).splitlines()[0]}", file=sys.stderr)
        return 2
    winner = decide(results[DEFAULT_NAME], results[CHALLENGER])
    args.out.mkdir(parents=True, exist_ok=True)
    record = {"winner": winner, "candidates": {n: asdict(r) for n, r in results.items()}}
    (args.out / "decision.json").write_text(json.dumps(record, indent=2) + "\n", encoding="utf-8")
    (args.out / "README.md").write_text(page(results, winner), encoding="utf-8")
    print(f"winner: {winner} -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
