"""Run the mitigation study declared in study.yaml, resumably, two processes at a time.

Every step is a ``repro`` stage command (the pipeline's own code) run in a work
directory outside the checkout: roll-outs and reward nets are shared between variants
that have the same parameters for them; each variant trains and evaluates its agents on
its merged ``params.yaml`` (params.yaml + study scale + the variant's keys). Finished
steps are skipped, so an interrupted study resumes. ``collect`` writes the study tables
into ``repro/study/`` of the checkout.

Usage::

    python studies/mitigation/run.py run --stage a --checkpoints data/checkpoints
    python studies/mitigation/run.py run --stage b --checkpoints data/checkpoints
    python studies/mitigation/run.py collect
"""

from __future__ import annotations

import argparse
import copy
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
DEFAULT_WORK = Path(os.environ.get("SNAKE_STUDY_DIR", Path.home() / ".cache/snake-trex-study"))


def merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in over.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def digest(*parts: object) -> str:
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:12]


@dataclass
class Task:
    name: str
    commands: list[list[str]]
    done: Path
    deps: list[str] = field(default_factory=list)
    cwd: Path = ROOT


class Study:
    def __init__(
        self, work: Path, checkpoints: Path, python: str, profile: Path | None = None
    ) -> None:
        self.spec = yaml.safe_load((HERE / "study.yaml").read_text())
        self.base = yaml.safe_load((ROOT / "params.yaml").read_text())
        self.profile = yaml.safe_load(profile.read_text()) if profile else {}
        self.work = work
        self.checkpoints = checkpoints.resolve()
        self.python = python
        self.tasks: dict[str, Task] = {}

    # -- parameters and shared artefacts ----------------------------------------------
    def params(self, variant: str, extra: dict | None = None) -> dict:
        p = merge(self.base, self.spec["scale"])
        p = merge(p, self.spec["variants"].get(variant, {}))
        return merge(merge(p, extra or {}), self.profile)

    def repro(self, *args: str) -> list[str]:
        return [self.python, "-m", "snake_trex.cli", *args]

    def demos(self, p: dict) -> tuple[str, Path]:
        key = digest(p["env"], p["rollout"])
        path = self.work / "shared" / f"demos_{key}.npz"
        name = f"demos_{key}"
        if name not in self.tasks:
            pfile = self.write_params(path.parent / f"params_demos_{key}.yaml", p)
            self.add(
                Task(
                    name,
                    [
                        self.repro(
                            "rollout",
                            "--params",
                            str(pfile),
                            "--checkpoints",
                            str(self.checkpoints),
                            "--out",
                            str(path),
                            "--no-progress",
                        )
                    ],
                    path,
                )
            )
        return name, path

    def nets(self, p: dict, approach: str) -> tuple[list[str], Path]:
        demos_task, demos = self.demos(p)
        key = digest(p["env"], p["rollout"], p["data"], p["reward_net"])
        directory = self.work / "shared" / f"nets_{key}"
        pfile = self.write_params(directory / "params.yaml", p)
        names = []
        for seed in p["reward_net"]["seeds"]:
            out = directory / f"{approach}_{seed}.pt"
            name = f"net_{key}_{approach}_{seed}"
            if name not in self.tasks:
                self.add(
                    Task(
                        name,
                        [
                            self.repro(
                                "train-reward",
                                "--params",
                                str(pfile),
                                "--approach",
                                approach,
                                "--seed",
                                str(seed),
                                "--demonstrations",
                                str(demos),
                                "--out",
                                str(out),
                                "--metrics",
                                str(directory / f"{approach}_{seed}.json"),
                                "--no-progress",
                            )
                        ],
                        out,
                        [demos_task],
                    )
                )
            names.append(name)
        return names, directory

    def write_params(self, path: Path, p: dict) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        text = yaml.safe_dump(p, sort_keys=False)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
        return path

    def add(self, task: Task) -> None:
        self.tasks[task.name] = task

    def evaluate(self, pfile: Path, vdir: Path, agent_dir: Path, run: str) -> list[str]:
        """The evaluation of one trained agent or control: metrics and its published curve."""
        return self.repro(
            "evaluate-policy",
            "--params",
            str(pfile),
            "--policy",
            str(agent_dir),
            "--out",
            str(vdir / "metrics" / f"{run}.json"),
            "--curve",
            str(vdir / "curves" / f"{run}.tsv"),
        )

    # -- variants ---------------------------------------------------------------------
    def variant(self, variant: str, approaches: list[str]) -> None:
        p = self.params(variant)
        vdir = self.work / "variants" / variant
        pfile = self.write_params(vdir / "params.yaml", p)
        demos_task, demos = self.demos(p)
        for approach in approaches:
            net_tasks, net_dir = self.nets(p, approach)
            for agent in p["policy"]["agents"]:
                run = f"{approach}_{agent}"
                metrics = vdir / "metrics" / f"{run}.json"
                name = f"{variant}/{run}"
                self.add(
                    Task(
                        name,
                        [
                            self.repro(
                                "train-policy",
                                "--params",
                                str(pfile),
                                "--approach",
                                approach,
                                "--agent",
                                str(agent),
                                "--reward-dir",
                                str(net_dir),
                                "--demonstrations",
                                str(demos),
                                "--out",
                                str(vdir / "policy"),
                                "--no-progress",
                            ),
                            self.evaluate(pfile, vdir, vdir / "policy" / run, run),
                        ],
                        metrics,
                        [*net_tasks, demos_task],
                    )
                )

    def probes(self) -> None:
        """A reward probe per variant and approach whose agents are done: the variant's nets
        score the fixed behaviours, the demonstrations and the variant's own agents."""
        for variant in self.spec["variants"]:
            vdir = self.work / "variants" / variant
            if not (vdir / "metrics").is_dir():
                continue
            done = sorted(m.stem for m in (vdir / "metrics").glob("*.json"))
            for approach in sorted({d.rsplit("_", 1)[0] for d in done}):
                base = self.params(variant)
                _, demos = self.demos(base)
                _, net_dir = self.nets(base, approach)
                # the nets were trained on ``base``; only the probe's lists differ
                p = copy.deepcopy(base)
                p["reward_net"]["approaches"] = [approach]
                p["policy"]["agents"] = sorted(
                    int(d.rsplit("_", 1)[1]) for d in done if d.rsplit("_", 1)[0] == approach
                )
                pfile = self.write_params(vdir / f"params_probe_{approach}.yaml", p)
                out = vdir / f"probe_{approach}.csv"
                self.add(
                    Task(
                        f"{variant}/probe_{approach}",
                        [
                            self.repro(
                                "probe",
                                "--params",
                                str(pfile),
                                "--demonstrations",
                                str(demos),
                                "--reward-dir",
                                str(net_dir),
                                "--policy-dir",
                                str(vdir / "policy"),
                                "--out",
                                str(out),
                            )
                        ],
                        out,
                    )
                )

    def controls(self, kinds: list[str], label: str, extra: dict | None = None) -> None:
        p = self.params("baseline", extra)
        p["controls"]["kinds"] = list(kinds)
        vdir = self.work / "controls" / label
        pfile = self.write_params(vdir / "params.yaml", p)
        for kind in kinds:
            metrics = vdir / "metrics" / f"{kind}.json"
            self.add(
                Task(
                    f"{label}/{kind}",
                    [
                        self.repro(
                            "train-control",
                            "--params",
                            str(pfile),
                            "--kind",
                            kind,
                            "--out",
                            str(vdir / "control"),
                            "--no-progress",
                        ),
                        self.evaluate(pfile, vdir, vdir / "control" / kind, kind),
                    ],
                    metrics,
                )
            )

    # -- execution --------------------------------------------------------------------
    def run(self, jobs: int, env: dict[str, str]) -> None:
        logs = self.work / "logs"
        logs.mkdir(parents=True, exist_ok=True)
        pending = {n: t for n, t in self.tasks.items() if not t.done.exists()}
        done = {n for n, t in self.tasks.items() if t.done.exists()}
        running: dict[str, tuple[subprocess.Popen, list[list[str]]]] = {}
        start = time.time()
        print(f"{len(pending)} tasks to run, {len(done)} done", flush=True)
        while pending or running:
            for name, (proc, rest) in list(running.items()):
                if proc.poll() is None:
                    continue
                if proc.returncode != 0:
                    raise SystemExit(f"task {name} failed (exit {proc.returncode}); see {logs}")
                if rest:
                    running[name] = (self.start(name, rest[0], logs, env), rest[1:])
                    continue
                del running[name]
                done.add(name)
                print(f"[{time.time() - start:6.0f} s] done {name}", flush=True)
            ready = [n for n, t in pending.items() if all(d in done for d in t.deps)]
            for name in ready[: max(0, jobs - len(running))]:
                task = pending.pop(name)
                task.done.parent.mkdir(parents=True, exist_ok=True)
                running[name] = (self.start(name, task.commands[0], logs, env), task.commands[1:])
                print(f"[{time.time() - start:6.0f} s] start {name}", flush=True)
            time.sleep(1.0)

    def start(self, name: str, cmd: list[str], logs: Path, env: dict[str, str]) -> subprocess.Popen:
        log = open(logs / (name.replace("/", "__") + ".log"), "a")  # noqa: SIM115
        log.write("$ " + " ".join(cmd) + "\n")
        log.flush()
        return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, env=env)


def stage_b_variants(results: Path, n_best: int) -> list[str]:
    """The ``n_best`` variants of stage A by the declared criterion, plus the baseline."""
    rows = json.loads((results / "stage_a_ranking.json").read_text())
    best = [r["variant"] for r in rows[:n_best]]
    return best + ([] if "baseline" in best else ["baseline"])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("action", choices=["run", "probe", "collect"])
    parser.add_argument("--stage", choices=["a", "b"], default="a")
    parser.add_argument("--work", type=Path, default=DEFAULT_WORK)
    parser.add_argument("--checkpoints", type=Path, default=ROOT / "data/checkpoints")
    parser.add_argument("--results", type=Path, default=ROOT / "repro/study")
    parser.add_argument("--code", type=Path, default=None, help="src/ of a code snapshot")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--profile", type=Path, default=None, help="e.g. params/smoke.yaml")
    args = parser.parse_args()
    study = Study(args.work, args.checkpoints, sys.executable, args.profile)
    if args.action == "collect":
        from collect import collect  # type: ignore[import-not-found]

        collect(study, args.results)
        return
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
    if args.code is not None:
        env["PYTHONPATH"] = str(args.code)
    spec = study.spec
    if args.action == "probe":
        study.probes()
        study.tasks = {n: t for n, t in study.tasks.items() if "/probe_" in n}
    elif args.stage == "a":
        for variant in spec["variants"]:
            study.variant(variant, spec["approaches_a"])
        study.controls(spec["controls"], "study_scale")
        study.controls(["ground_truth"], "paper_scale", {"policy": {"total_timesteps": 1_000_000}})
    else:
        for variant in stage_b_variants(args.results, spec["n_best"]):
            study.variant(variant, spec["approaches_b"])
    study.run(args.jobs, env)
    shutil.copy(HERE / "study.yaml", args.work / "study.yaml")


if __name__ == "__main__":
    main()
