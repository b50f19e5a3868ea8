"""What passing over finished stages costs ``repro run-pipeline`` (docs/pipeline.md,
"Using both cores").

A run resumed in a later session (the calibration's re-run, one part per session) first
meets every stage an earlier part finished. Measured in one run, in ``--root``:

* one ``dvc status`` of the whole pipeline (what ``run-pipeline`` asks first, then starts
  only :func:`snake_trex.pipeline.parallel.still_to_run`);
* ``dvc --wait-for-lock repro --single-item <stage>`` of ``--sample`` up-to-date stages,
  one after another (what ``run-pipeline`` started for each such stage before): seconds
  each, and that rate times the pipeline's up-to-date stages, divided by ``--jobs``.

Run it where nothing else uses the clone (``dvc status`` cannot read outputs a running
stage holds). Usage:
``python benchmarks/up_to_date_pass.py --root calibration [--sample 10] [--jobs 2]``
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import time
from pathlib import Path

from snake_trex.pipeline.parallel import changed_stages, stage_graph, still_to_run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=Path("."))
    parser.add_argument("--sample", type=int, default=10)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    graph = stage_graph(args.root)
    began = time.perf_counter()
    changed = changed_stages(args.root)
    status_s = time.perf_counter() - began
    fresh = sorted(set(graph) - set(still_to_run(graph, changed)))
    print(f"{args.root}: {len(graph)} stages, {len(fresh)} up to date")
    print(f"one dvc status:             {status_s:7.1f} s")
    if not fresh:
        return
    dvc = shutil.which("dvc") or str(Path(sys.executable).with_name("dvc"))
    sample = fresh[: args.sample]
    began = time.perf_counter()
    for stage in sample:
        subprocess.run(
            [dvc, "--wait-for-lock", "repro", "--single-item", stage],
            cwd=args.root,
            check=True,
            capture_output=True,
        )
    each = (time.perf_counter() - began) / len(sample)
    total = each * len(fresh) / args.jobs
    print(f"dvc repro of an up-to-date stage: {each:5.1f} s each ({len(sample)} timed)")
    print(
        f"all {len(fresh)} that way, {args.jobs} at a time: {total:7.1f} s "
        f"= {total / status_s:.0f} x the one status"
    )


if __name__ == "__main__":
    main()
