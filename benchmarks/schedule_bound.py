"""Where a pipeline run's wall time went, and what any 2-core schedule could do (issue 12).

Reads ``repro/timing.json`` (written by ``repro run-pipeline``) and DVC's stage graph and
prints: the work by stage kind, the critical path, the lower bound max(critical path,
work / jobs) that no schedule on ``jobs`` cores beats, how close the run came to it,
the stage slots left empty (jobs x wall - work) and what ran meanwhile (from the stages'
start and end offsets; a stage with worker threads or processes fills part of the slot
beside it), and by how much the PPO stages (demonstrator, agents, controls) would
have to speed up for the bound to meet ``--target-minutes``.

A run resumed in parts (one ``repro run-pipeline`` per session, finished stages restored
from the run-cache) is read as one: ``--timing part1.json part2.json ...``
(:func:`snake_trex.pipeline.timing.merged_parts`); its wall time is the parts' sum and the
seconds of stages a part's end interrupted are printed as lost.

Usage: ``python benchmarks/schedule_bound.py [--timing repro/timing.json ...] [--target-minutes M]``
"""

from __future__ import annotations

import argparse
import json
from collections import defaultdict
from pathlib import Path

from snake_trex.pipeline.parallel import stage_graph
from snake_trex.pipeline.timing import (
    critical_path,
    empty_slots_by_company,
    lower_bound,
    merged_parts,
    speedup_needed,
    stage_kind,
)

PPO_KINDS = ("demonstrate", "policy", "control")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timing", type=Path, nargs="+", default=[Path("repro/timing.json")])
    parser.add_argument("--root", type=Path, default=Path("."))
    parser.add_argument("--target-minutes", type=float, default=80.0)
    args = parser.parse_args()
    parts = [json.loads(path.read_text()) for path in args.timing]
    seconds, wall, lost = merged_parts(parts)
    upstream = stage_graph(args.root)
    jobs = parts[0]["jobs"]
    work = sum(seconds.values())
    for path, timing in zip(args.timing, parts, strict=True):
        print(
            f"{path}: {timing.get('cpu_model')}, {timing.get('cpu_count', '?')} cores, "
            f"--jobs {timing['jobs']}, load average at start "
            f"{timing.get('load_average_at_start', '?')}, wall {timing['wall_time_s']:.0f} s"
        )
    print(f"wall time            {wall:8.0f} s  ({wall / 60:.1f} min)")
    print(f"work (sum of stages) {work:8.0f} s  -> work / jobs {work / jobs:.0f} s")
    if len(parts) > 1:
        print(f"lost to interrupted  {lost:8.0f} s  (stages a part's end stopped, run again)")
    slots: dict[str, float] = defaultdict(float)
    for timing in parts:
        for company, slot_s in empty_slots_by_company(
            timing["stages"], timing["jobs"], timing["wall_time_s"]
        ).items():
            slots[company] += slot_s
    empty = sum(t["jobs"] * t["wall_time_s"] for t in parts) - sum(
        s["seconds"] for t in parts for s in t["stages"]
    )
    print(f"empty stage slots    {empty:8.0f} s, while these ran:")
    for company, slot_s in sorted(slots.items(), key=lambda kv: -kv[1]):
        print(f"  {company:30s} {slot_s:6.0f} s")
    by_kind: dict[str, list[float]] = defaultdict(list)
    for stage, t in seconds.items():
        by_kind[stage_kind(stage)].append(t)
    print("\n| stage | runs | total s | mean s | share of work |\n| --- | --- | --- | --- | --- |")
    for kind, times in sorted(by_kind.items(), key=lambda kv: -sum(kv[1])):
        total = sum(times)
        print(
            f"| {kind} | {len(times)} | {total:.0f} | {total / len(times):.0f} "
            f"| {total / work:.1%} |"
        )
    length, chain = critical_path(upstream, seconds)
    print(f"\ncritical path {length:.0f} s: " + " -> ".join(chain))
    bound = lower_bound(upstream, seconds, jobs)
    print(f"lower bound of any {jobs}-core schedule: {bound:.0f} s ({bound / 60:.1f} min)")
    print(f"this run: {wall / bound:.3f} x the bound")
    target = args.target_minutes * 60
    ppo = [s for s in seconds if stage_kind(s) in PPO_KINDS]
    if bound <= target:
        print(f"the bound is within {args.target_minutes:.0f} min already")
        return
    factor = speedup_needed(upstream, seconds, jobs, target, ppo)
    what = "out of reach" if factor is None else f"{factor:.2f}x"
    print(
        f"for a bound of {args.target_minutes:.0f} min the {len(ppo)} PPO stages "
        f"({', '.join(PPO_KINDS)}) must get faster by {what}"
    )


if __name__ == "__main__":
    main()
