"""Did two pipeline runs produce the same bytes? Stage by stage, file by file.

"Same params and seed give the same bytes on the same machine": this compares the
outputs two runs recorded in their ``dvc.lock`` files, looking inside directory outputs
through each run's DVC cache (``<cache>/files/md5/xx/yyyy.dir`` manifests) or, for the
outputs kept in git instead (``cache: false``), through the run's checkout, and ignores
what must differ between runs: provenance records (commit, wall time, date), in files
of their own or inside JSON and Markdown outputs, the reward nets' epoch times, and SB3's
metadata in its model zips.

Usage::

    python benchmarks/same_bytes.py --old OLD_CHECKOUT --old-cache OLD_CACHE \\
        --new NEW_CHECKOUT --new-cache NEW_CACHE

(a checkout: the clone a run ran in, or a ``git worktree`` of the commit that holds its
``dvc.lock`` and ``repro/``.) Prints one line per stage: ``same``, or the files whose
results differ; exit 0. A file that differs in run records only counts as the same and
is counted separately; for an SB3 model zip that means its other members (weights,
optimizer state, torch variables, versions) are equal and its ``data`` member is not (SB3
writes the start time, the episodes' wall times and memory addresses there, beside the
settings).
"""

from __future__ import annotations

import argparse
import json
import zipfile
from pathlib import Path

import yaml

from snake_trex.pipeline.integrity import dir_entries

#: Outputs that record the run, not its results.
RUN_RECORDS = ("provenance.json", "timing.json")
#: The member of an SB3 model zip that holds wall-clock metadata (start time, the episode
#: buffer's times, memory addresses in reprs); the weights are in the other members.
SB3_METADATA = "data"
#: Keys of a JSON output that record the run (its provenance, reward-net epoch times).
RUN_RECORD_KEYS = frozenset({"provenance", "epoch_seconds"})
#: Words that mark a line of a Markdown output as the provenance record of the run.
RUN_RECORD_WORDS = ("created_utc", "git_commit", "wall_time_s")


def _is_run_record(path: str) -> bool:
    return path.endswith(RUN_RECORDS)


def output_files(checkout: Path, cache: Path) -> dict[str, dict[str, tuple[str, Path]]]:
    """Stage -> {output file: (md5, where its bytes are)} from ``checkout/dvc.lock``.

    Directories are expanded through the cache's ``.dir`` manifest, or, for outputs kept
    in git instead (not in the cache), through the checkout.
    """
    lock = yaml.safe_load((checkout / "dvc.lock").read_text())

    def blob(md5: str) -> Path:
        return cache / "files" / "md5" / md5[:2] / md5[2:]

    stages: dict[str, dict[str, tuple[str, Path]]] = {}
    for stage, spec in lock["stages"].items():
        files: dict[str, tuple[str, Path]] = {}
        for out in spec.get("outs", []):
            path, md5 = out["path"], out["md5"]
            if not md5.endswith(".dir"):
                files[path] = (md5, blob(md5) if blob(md5).is_file() else checkout / path)
            elif blob(md5).is_file():
                for entry in json.loads(blob(md5).read_text()):
                    files[f"{path}/{entry['relpath']}"] = (entry["md5"], blob(entry["md5"]))
            else:
                for entry in dir_entries(checkout / path):
                    rel = f"{path}/{entry['relpath']}"
                    files[rel] = (entry["md5"], checkout / rel)
        stages[stage] = {p: v for p, v in files.items() if not _is_run_record(p)}
    return stages


def _without_records(value: object) -> object:
    if isinstance(value, dict):
        return {k: _without_records(v) for k, v in value.items() if k not in RUN_RECORD_KEYS}
    if isinstance(value, list):
        return [_without_records(v) for v in value]
    return value


def results_only(path: str, data: bytes) -> object:
    """An output's content without its run records (JSON keys, Markdown lines)."""
    if path.endswith(".json"):
        return _without_records(json.loads(data))
    if path.endswith(".md"):
        lines = data.decode().splitlines()
        return [line for line in lines if not any(w in line for w in RUN_RECORD_WORDS)]
    return data


def same_weights(old: Path, new: Path) -> bool:
    """Two SB3 model zips whose members other than :data:`SB3_METADATA` are equal."""
    try:
        with zipfile.ZipFile(old) as a, zipfile.ZipFile(new) as b:
            names = set(a.namelist()) - {SB3_METADATA}
            if names != set(b.namelist()) - {SB3_METADATA} or not names:
                return False
            return all(a.read(n) == b.read(n) for n in names)
    except (OSError, zipfile.BadZipFile):
        return False


def compare(
    old: dict[str, tuple[str, Path]], new: dict[str, tuple[str, Path]]
) -> tuple[list[str], list[str]]:
    """(paths whose results differ or that one run lacks, paths that differ in records only).

    Records: a model zip's metadata (:func:`same_weights`), a JSON or Markdown output's
    provenance and timings (:func:`results_only`).
    """
    differ, records_only = [], []
    for p in sorted(old.keys() | new.keys()):
        if p in old and p in new and old[p][0] == new[p][0]:
            continue
        if p not in old or p not in new:
            differ.append(p)
        elif p.endswith(".zip"):
            (records_only if same_weights(old[p][1], new[p][1]) else differ).append(p)
        else:
            a, b = old[p][1].read_bytes(), new[p][1].read_bytes()
            same = results_only(p, a) == results_only(p, b)
            (records_only if same else differ).append(p)
    return differ, records_only


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for run in ("old", "new"):
        parser.add_argument(f"--{run}", type=Path, required=True, help=f"the {run} run's checkout")
        parser.add_argument(f"--{run}-cache", type=Path, required=True, help="its DVC cache")
    args = parser.parse_args()
    old = output_files(args.old, args.old_cache)
    new = output_files(args.new, args.new_cache)
    same = 0
    for stage in sorted(old.keys() | new.keys()):
        if stage not in old or stage not in new:
            print(f"{stage}: only in the {'new' if stage in new else 'old'} run")
            continue
        diff, records_only = compare(old[stage], new[stage])
        n = len(new[stage])
        note = f", {len(records_only)} differ in run records only" if records_only else ""
        if diff:
            print(f"{stage}: {len(diff)} of {n} files differ{note}: {', '.join(diff[:5])}")
        else:
            same += 1
            print(f"{stage}: same ({n} files{note})")
    print(f"{same} of {len(old.keys() | new.keys())} stages produced the same results")


if __name__ == "__main__":
    main()
