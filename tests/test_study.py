"""Study 2 (issue 20, studies/paper_scale/): the declared criterion, the study table over
``dvc exp show --json``, the variants as ``dvc exp run --queue`` commands, and the study
pipeline run as DVC experiments in a scratch copy."""

from __future__ import annotations

import functools
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml
from typer.testing import CliRunner

from conftest import (
    ROOT,
    agent_metrics,
    cli_one_line_exit_2,
    one_line_exit_2,
    repro_params,
    tracked_files,
)
from snake_trex.cli import app
from snake_trex.config import merge_overrides, parse_params
from snake_trex.evaluation.controls import Stat
from snake_trex.pipeline import study_queue
from snake_trex.report.study import (
    carry_records,
    experiment_records,
    experiment_summary,
    pooled_stat,
    study_rows,
    walks,
)

STUDY = ROOT / "studies" / "paper_scale"
DECLARATION = yaml.safe_load((STUDY / "study.yaml").read_text())


def queue_commands(declaration: dict, names: list[str], stage_b: bool, study: Path = STUDY):  # type: ignore[no-untyped-def]
    """The study's ``dvc exp run --queue`` commands, as its queue_variants.py runs them."""
    return study_queue.queue_commands(declaration, names, stage_b, study.relative_to(ROOT))


def _row(distance: float, true_return: float) -> dict:
    return agent_metrics(distance, true_return)


UNTRAINED = Stat(30.0, 2.0)  # walks above 36


@pytest.mark.parametrize(
    ("distance", "true_return", "expected"),
    [(1.0, 36.1, True), (0.99, 100.0, False), (5.0, 36.0, False), (-3.0, 80.0, False)],
)
def test_an_agent_walks_only_far_enough_and_above_the_untrained_control(
    distance: float, true_return: float, expected: bool
) -> None:
    assert walks(_row(distance, true_return), UNTRAINED, min_distance=1.0) is expected


def test_the_yardstick_passes_with_a_majority_of_walking_ground_truth_agents() -> None:
    agents = {"pair_0": _row(2.0, 50.0), "pair_1": _row(0.1, 50.0), "pair_2": _row(3.0, 20.0)}
    truth = {f"ground_truth_{a}": _row(4.0, 60.0) for a in range(3)}
    s = experiment_summary(agents, truth, UNTRAINED, 1.0)
    assert (s["walking"], s["n_agents"], s["gt_walking"]) == (1, 3, 3)
    assert s["yardstick_passes"] is True
    assert s["mean_true_return"] == pytest.approx(40.0)
    assert s["true_return_threshold"] == pytest.approx(36.0)
    truth["ground_truth_1"] = _row(0.2, 60.0)
    truth["ground_truth_2"] = _row(0.2, 60.0)
    assert experiment_summary(agents, truth, UNTRAINED, 1.0)["yardstick_passes"] is False
    with pytest.raises(ValueError, match="needs agents"):
        experiment_summary({}, truth, UNTRAINED, 1.0)


def test_the_untrained_control_pools_every_episode() -> None:
    def evaluation(*returns: float) -> dict:
        episodes = [{"ground_truth_return": r} for r in returns]
        return {"protocols": {"mean_action": {"episodes": episodes}}}

    stat = pooled_stat([evaluation(1.0, 3.0), evaluation(5.0, 7.0)])
    assert stat.mean == pytest.approx(4.0)
    assert stat.std == pytest.approx(math.sqrt(5.0))  # population std of 1, 3, 5, 7
    with pytest.raises(ValueError):
        pooled_stat([])


def _exp_show(summaries: dict[str, dict | None]) -> list[dict]:
    """The shape of DVC 3's ``dvc exp show --json``: the workspace, then the baseline
    commit with its experiments."""
    params = "studies/paper_scale/params.yaml"
    metrics = "studies/paper_scale/metrics/summary.json"
    revs = []
    for name, summary in summaries.items():
        data: dict = {"params": {params: {"data": {"policy": {"agents": [0, 1, 2]}}}}}
        data["metrics"] = {metrics: {"data": summary}} if summary is not None else {}
        revs.append({"rev": "0" * 40, "name": name, "data": data})
    return [
        {"rev": "workspace", "name": None, "data": {}, "error": None, "experiments": None},
        {
            "rev": "1" * 40,
            "name": "main",
            "data": {},
            "experiments": [
                {
                    "revs": [r],
                    "executor": {"state": "success" if r["data"]["metrics"] else "failed"},
                }
                for r in revs
            ],
        },
    ]


def test_the_study_table_keeps_every_declared_variant_in_order_and_ranks_the_done() -> None:
    done = {"walking": 1, "mean_true_return": 40.0, "n_agents": 3, "yardstick_passes": True}
    better = {"walking": 2, "mean_true_return": 10.0, "n_agents": 3, "yardstick_passes": True}
    no_yardstick = {"walking": 3, "mean_true_return": 90.0, "yardstick_passes": False}
    records = experiment_records(
        _exp_show(
            {"baseline": done, "std1": better, "bradley_terry": None, "deterministic": no_yardstick}
        ),
        "paper_scale/params.yaml",
        "paper_scale/metrics/summary.json",
    )
    assert records["baseline"]["params"] == {"policy": {"agents": [0, 1, 2]}}
    rows = study_rows(DECLARATION["variants"], records)
    assert [r["variant"] for r in rows] == list(DECLARATION["variants"])
    by = {r["variant"]: r for r in rows}
    assert (by["std1"]["rank"], by["baseline"]["rank"]) == (1, 2)  # walking agents first
    assert by["bradley_terry"]["status"] == "failed"
    assert by["trex_wrapper"]["status"] == "not run"
    assert "rank" not in by["trex_wrapper"]
    assert "rank" not in by["deterministic"]  # done, but its yardstick failed


REMEDIES = ROOT / "studies" / "remedies"  # study 3 (issue 20): the remedies beyond the thesis


@pytest.mark.parametrize("study", [STUDY, REMEDIES], ids=lambda p: p.name)
def test_every_declared_variant_is_valid_params(study: Path) -> None:
    base = yaml.safe_load((study / "params.yaml").read_text())
    declaration = yaml.safe_load((study / "study.yaml").read_text())
    assert "baseline" in declaration["variants"]
    assert declaration["variants"]["baseline"]["set"] == {}
    for name, spec in declaration["variants"].items():
        assert set(spec) <= {"within_thesis", "set"}, name
        assert all(k.split(".")[0] in base for k in spec["set"]), name
        parse_params(study_queue.with_settings(base, spec["set"]), f"variant {name}")
    stage_b = merge_overrides(base, declaration["stage_b"])
    assert parse_params(stage_b, "stage_b").policy.agents == (0, 1, 2, 3, 4)


def test_study_3_queues_its_variants_and_rolls_out_drex_demonstrations_for_every_net() -> None:
    declaration = yaml.safe_load((REMEDIES / "study.yaml").read_text())
    (cmd,) = queue_commands(declaration, ["relabel"], stage_b=False, study=REMEDIES)
    assert cmd[-1] == "studies/remedies/dvc.yaml" and cmd[5] == "relabel"
    assert "studies/remedies/params.yaml:relabel.rounds=9" in cmd
    base = yaml.safe_load((REMEDIES / "params.yaml").read_text())
    for name in ("relabel", "relabel_trex_wrapper"):
        settings = declaration["variants"][name]["set"]
        relabel = {k.split(".")[1]: v for k, v in settings.items() if k.startswith("relabel.")}
        p = parse_params(merge_overrides(base, {"relabel": relabel}))
        offline_pairs = p.data.n_train * p.data.n_sub // 2  # 10,000 at paper scale
        assert 0 < p.relabel.label_budget <= offline_pairs // 10  # the declared budget
    stages = yaml.safe_load((REMEDIES / "dvc.yaml").read_text())["stages"]
    assert list(stages)[:3] == ["demonstrate", "rollout", "noise_rollout"]
    assert "data/noise_demonstrations.npz" in stages["reward_net"]["deps"]
    assert "--noise-demonstrations data/noise_demonstrations.npz" in stages["reward_net"]["cmd"]
    # study 2's pipeline has no noise stage: the two differ only there
    study2 = yaml.safe_load((STUDY / "dvc.yaml").read_text())["stages"]
    assert set(stages) - set(study2) == {"noise_rollout"}


def test_a_variant_is_one_queued_dvc_experiment_with_its_keys_set() -> None:
    (cmd,) = queue_commands(DECLARATION, ["trex_wrapper"], stage_b=False)
    assert cmd[:6] == ["dvc", "exp", "run", "--queue", "-n", "trex_wrapper"]
    assert cmd[-1] == "studies/paper_scale/dvc.yaml"
    sets = [cmd[i + 1] for i, word in enumerate(cmd) if word == "-S"]
    assert 'studies/paper_scale/params.yaml:policy.reward_ensemble="mean"' in sets
    assert "studies/paper_scale/params.yaml:policy.ctrl_cost=0.1" in sets
    (cmd,) = queue_commands(DECLARATION, ["baseline"], stage_b=True)
    assert cmd[5] == "baseline-b"
    assert "studies/paper_scale/params.yaml:policy.agents=[0, 1, 2, 3, 4]" in cmd
    every = queue_commands(DECLARATION, [], stage_b=False)
    assert [c[5] for c in every] == list(DECLARATION["variants"])


def test_an_unknown_variant_or_option_exits_2_with_one_line(
    capsys: pytest.CaptureFixture[str],
) -> None:
    code = study_queue.main(STUDY, ["--dry-run", "nonsense"])
    one_line_exit_2(code, capsys.readouterr().err, "nonsense")
    code = study_queue.main(STUDY, ["--jobs"])
    one_line_exit_2(code, capsys.readouterr().err, "--jobs")


def test_study_commands_name_a_bad_input_and_write_nothing(tmp_path: Path) -> None:
    runner = CliRunner()
    out = tmp_path / "out"
    result = runner.invoke(
        app,
        ["study-summary", "--criterion", "walks", "--params", str(STUDY / "params.yaml"),
         "--metrics", str(tmp_path / "none"), "--curves", str(tmp_path), "--out",
         str(out / "s.json")],
    )  # fmt: skip
    cli_one_line_exit_2(result, "pair_0.json: file is missing")
    bad = tmp_path / "exp.json"
    bad.write_text('{"not": "a list"}')
    result = runner.invoke(
        app,
        ["study-table", "--study", str(STUDY / "study.yaml"), "--exp-json", str(bad),
         "--out-dir", str(out)],
    )  # fmt: skip
    cli_one_line_exit_2(result, "exp.json: not the output")
    bad.write_text("[]")
    result = runner.invoke(
        app,
        ["study-table", "--study", str(STUDY / "study.yaml"), "--exp-json", str(bad),
         "--out-dir", str(out), "--previous", str(tmp_path)],
    )  # fmt: skip
    cli_one_line_exit_2(result, "experiments.json: file is missing")
    assert not out.exists()
    # study-prewarm: an unknown variant, a study without its pipeline; params.yaml untouched
    before = (STUDY / "params.yaml").read_bytes()
    result = runner.invoke(app, ["study-prewarm", "--study", str(STUDY / "study.yaml"), "nope"])
    cli_one_line_exit_2(result, "unknown variant(s) nope")
    lone = tmp_path / "lone"
    lone.mkdir()
    shutil.copy(STUDY / "study.yaml", lone / "study.yaml")
    shutil.copy(STUDY / "params.yaml", lone / "params.yaml")
    result = runner.invoke(app, ["study-prewarm", "--study", str(lone / "study.yaml")])
    cli_one_line_exit_2(result, "holds no dvc.yaml")
    assert (STUDY / "params.yaml").read_bytes() == before
    assert (lone / "params.yaml").read_bytes() == before and not (lone / "prewarm").exists()


def test_a_variant_without_a_result_is_carried_from_the_earlier_table() -> None:
    fresh = {"summary": {"walking": 0}, "rev": "b" * 40, "status": "success"}
    earlier = {"summary": {"walking": 1}, "rev": "a" * 40, "status": "success"}
    current = {"baseline": fresh, "std1": {"summary": None, "status": "failed"}}
    previous = {"baseline": earlier, "std1": earlier, "bradley_terry": {"summary": None},
                "undeclared": earlier}  # fmt: skip
    records = carry_records(current, previous, ["baseline", "std1", "bradley_terry"])
    assert records["baseline"] == fresh  # a result of this session always wins
    assert records["std1"] == {**earlier, "carried": True}
    assert "bradley_terry" not in records and "undeclared" not in records
    rows = {r["variant"]: r for r in study_rows(DECLARATION["variants"], records)}
    assert rows["std1"]["carried_from"] == "aaaaaaa" and "carried_from" not in rows["baseline"]


def test_every_record_keeps_the_commit_its_experiment_ran_from() -> None:
    done = {"walking": 0, "mean_true_return": 1.0, "yardstick_passes": True}
    records = experiment_records(
        _exp_show({"baseline": done, "std1": None}),
        "paper_scale/params.yaml",
        "paper_scale/metrics/summary.json",
    )
    # the baseline commit of `dvc exp show`, not the experiment's own commit
    assert records["baseline"]["baseline"] == "1" * 40 and records["baseline"]["rev"] == "0" * 40
    assert records["std1"]["baseline"] == "1" * 40  # failed: no result, but its commit


def test_the_provenance_note_names_each_commit_and_what_ran_there() -> None:
    from snake_trex.report.study import provenance_note

    note = provenance_note({"baseline": "a" * 40, "relabel": "b" * 40, "drex": "b" * 40})
    assert note == (
        "Ran at commit aaaaaaa (the code of that commit, not of the current main): baseline. "
        "Ran at commit bbbbbbb (the code of that commit, not of the current main): relabel, "
        "drex."
    )
    note = provenance_note({"baseline": None, "std1": "c" * 40})
    assert note.startswith(
        "Ran at commit ccccccc (the code of that commit, not of the current main): std1."
    )
    assert "The commit is not recorded for baseline (" in note
    assert provenance_note({}) == "No declared variant has a result yet."


def test_the_study_page_says_which_commit_each_carried_variant_ran(tmp_path: Path) -> None:
    done = {"walking": 0, "mean_true_return": 1.0, "n_agents": 3, "yardstick_passes": True,
            "agents": {}, "ground_truth": {}}  # fmt: skip
    previous = tmp_path / "previous"
    previous.mkdir()
    records = {
        "baseline": {"summary": done, "rev": "a" * 40, "baseline": "c" * 40, "status": "success"},
        "std1": {"summary": done, "rev": "b" * 40, "status": "success"},  # an older record
    }
    (previous / "experiments.json").write_text(json.dumps(records))
    (tmp_path / "none.json").write_text("[]")
    out = tmp_path / "out"
    result = CliRunner().invoke(
        app,
        ["study-table", "--study", str(STUDY / "study.yaml"), "--exp-json",
         str(tmp_path / "none.json"), "--out-dir", str(out), "--previous", str(previous)],
    )  # fmt: skip
    assert result.exit_code == 0, result.output
    page = (out / "study.md").read_text()
    first, rest = page.split("\n\n", 1)
    assert first.startswith(
        "Ran at commit ccccccc (the code of that commit, not of the current main): baseline. "
    )
    assert "The commit is not recorded for std1 (" in first  # git has no commit b...b here
    assert rest.startswith("| rank | variant |")
    kept = json.loads((out / "experiments.json").read_text())
    assert kept["baseline"]["baseline"] == "c" * 40 and kept["std1"]["baseline"] is None


@pytest.mark.slow
@pytest.mark.xdist_group("calibration_and_study")  # beside test_calibration_pipeline
def test_a_study_runs_as_dvc_experiments_and_reuses_unchanged_stages(tmp_path: Path) -> None:
    """Study 3's pipeline (study 2's, generated by the same code, plus D-REX's noise
    roll-outs) with tiny budgets, in a scratch copy: its baseline, then the relabelling
    variant, which restores the demonstrator, both roll-outs and the ground-truth control
    from DVC's run-cache; then the study table over `dvc exp show --json`."""
    repo = tmp_path / "repo"
    for name in tracked_files():
        if name.startswith(
            (
                "repro/",
                "calibration/",
                "studies/calibration_switches/",
                "cross_task/",
                "data/",
                "models/",
            )
        ) or name.endswith("dvc.lock"):
            continue  # the switch study and the cross-task stage read the calibration's
            # files, not copied here
        if name == "dvc.yaml" or (
            name.startswith("studies/")
            and name.endswith("/dvc.yaml")
            and name != "studies/remedies/dvc.yaml"
        ):
            continue  # the other pipelines (test_pipeline.py; study 2's is study 3's without
            # the noise stage, studies 4 and 5 are study 3's generalised): DVC would parse
            # them again for every stage it runs
        target = repo / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, target)
    env = {
        **os.environ,
        "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}",
        "PYTHONPATH": str(repo / "src"),
    }

    def run(*cmd: str) -> str:
        result = subprocess.run(cmd, cwd=repo, env=env, capture_output=True, text=True)
        assert result.returncode == 0, (cmd, result.stdout[-3000:], result.stderr[-3000:])
        return result.stdout

    params = "studies/remedies/params.yaml"
    repro_params(repo, "--base", params, "--overlay", "params/smoke.yaml", "--out", params)
    # one net, one agent, 10 PPO batches of 256 steps (9 rounds fit), 6 noise roll-outs, in
    # the stage's own process (the workers' path: test_rl.py, and the snake DAG's smoke run)
    tiny = repo / "tiny.yaml"
    tiny.write_text(
        "reward_net: {seeds: [0]}\n"
        "policy: {agents: [0], total_timesteps: 2560, n_steps_total: 256, batch_size: 64}\n"
        "rollout: {workers: 1}\n"
        "noise_rollout: {levels: [0.0, 0.5, 1.0], episodes_per_level: 2}\n"
    )
    repro_params(repo, "--base", params, "--overlay", str(tiny), "--out", params)
    tiny.unlink()
    run("git", "init", "-q")
    run("git", "add", "-A")
    run("git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "smoke")
    declaration = yaml.safe_load((REMEDIES / "study.yaml").read_text())

    def experiment(name: str) -> str:
        (cmd,) = queue_commands(declaration, [name], stage_b=False, study=REMEDIES)
        cmd = [c for c in cmd if c != "--queue"]
        return run(*cmd[:3], "--temp", *cmd[3:])

    experiment("baseline")
    # the relabelling variant's stages on both cores into the run-cache: what the baseline
    # ran is restored, what relabelling changes runs; params.yaml keeps its bytes
    params_bytes = (repo / params).read_bytes()
    prewarmed = run("repro", "study-prewarm", "--study", "studies/remedies/study.yaml",
                    "relabel", "--jobs", "2")  # fmt: skip
    assert prewarmed.startswith("variant relabel: relabel.rounds=9, relabel.pairs_per_round=100")
    assert (repo / params).read_bytes() == params_bytes
    stage_logs = repo / "studies" / "remedies" / "prewarm" / "relabel"
    cached = (
        "demonstrate",
        "rollout",
        "noise_rollout",
        "reward_net@pair-0",
        "control@ground_truth-0",
    )
    for stage in cached:
        text = (stage_logs / f"{stage.replace('@', '_')}.log").read_text()
        assert f"Stage '{stage}' is cached" in text, (stage, text[-2000:])
    assert "Running stage 'policy@pair-0'" in (stage_logs / "policy_pair-0.log").read_text()
    assert json.loads((stage_logs / "timing.json").read_text())["jobs"] == 2
    # then the experiment itself runs nothing: every stage comes from the run-cache
    relabel = experiment("relabel")
    assert "Running stage" not in relabel and "is cached" in relabel, relabel[-3000:]
    shown = json.loads(run("dvc", "exp", "show", "--json"))
    (repo / "exp.json").write_text(json.dumps(shown))
    run("repro", "study-table", "--study", "studies/remedies/study.yaml",
        "--exp-json", "exp.json", "--out-dir", "results")  # fmt: skip
    records = json.loads((repo / "results" / "experiments.json").read_text())
    # each experiment ran the code of the commit it was made from, its commit's parent
    head = run("git", "rev-parse", "HEAD").strip()
    for name in ("baseline", "relabel"):
        assert records[name]["baseline"] == head
        assert run("git", "rev-parse", f"{_exp_rev(shown, name)}^1").strip() == head
    page = (repo / "results" / "study.md").read_text()
    assert page.startswith(
        f"Ran at commit {head[:7]} (the code of that commit, not of the current main): "
        "baseline, relabel."
    )
    assert records["relabel"]["params"]["relabel"]["rounds"] == 9
    assert records["baseline"]["params"]["relabel"]["rounds"] == 0
    summary = records["baseline"]["summary"]
    assert summary["n_agents"] == summary["gt_n_agents"] == 1  # the one agent of `tiny`
    # what dvc exp show leaves out is read from each experiment's commit
    demos = records["baseline"]["demonstrations"]
    assert demos["demo_best_distance"] >= demos["demo_mean_distance"]
    assert "noise_demo_mean_distance" not in demos  # R̂ of the baseline never saw them
    assert -1.0 <= demos["spearman_checkpoint_power"] <= 1.0
    assert (repo / "results" / "curves.png").stat().st_size > 0
    table = (repo / "results" / "study.csv").read_text().splitlines()
    assert len(table) == 1 + len(declaration["variants"])
    assert sum(",done," in line for line in table) == 2
    noise = json.loads(
        run(
            "git",
            "show",
            f"{_exp_rev(shown, 'baseline')}:studies/remedies/metrics/noise_demonstrations.json",
        )
    )
    assert noise["noise"] == [0.0, 0.0, 0.5, 0.5, 1.0, 1.0]
    text = run(
        "git",
        "show",
        f"{_exp_rev(shown, 'relabel')}:studies/remedies/metrics/policy/pair_0.json",
    )
    metrics = json.loads(text)
    assert [r["round"] for r in metrics["relabel"]["rounds"]] == list(range(9))
    assert metrics["relabel"]["rounds"][-1]["labels_total"] == 900
    assert metrics["reward"]["n_nets"] == 1
    # the study table's relabel.csv: one row per round of the relabelled agent
    rounds = (repo / "results" / "relabel.csv").read_text().splitlines()
    assert len(rounds) == 1 + 9 and all(line.startswith("relabel,pair_0,") for line in rounds[1:])
    # machine B: a clone of the shared git remote pulls both experiments (git refs, their
    # cached outputs, the run-cache) and reads them as its own
    origin, storage, clone = tmp_path / "origin.git", tmp_path / "storage", tmp_path / "b"
    run("git", "init", "-q", "--bare", str(origin))
    run("git", "remote", "add", "origin", str(origin))
    run("git", "push", "-q", "origin", "HEAD")
    run("dvc", "remote", "add", "--local", "-d", "storage", str(storage))
    pushed = run("repro", "study-push", "--study", "studies/remedies/study.yaml",
                 "--git-remote", "origin")  # fmt: skip
    assert "2 experiment(s) pushed" in pushed and "not run yet: masked_exploited" in pushed
    run("git", "clone", "-q", str(origin), str(clone))
    run_b = functools.partial(_run_in, clone, {**env, "PYTHONPATH": str(repo / "src")})
    run_b("dvc", "remote", "add", "--local", "-d", "storage", str(storage))
    bad = _run_in(clone, env, "repro", "study-pull", "--study", "studies/remedies/study.yaml",
                  "--git-remote", "origin", "drex", check=False)  # fmt: skip
    one_line_exit_2(bad.returncode, bad.stderr, "no experiment drex")
    run_b("repro", "study-pull", "--study", "studies/remedies/study.yaml",
          "--git-remote", "origin", "baseline", "relabel")  # fmt: skip
    (clone / "exp.json").write_text(run_b("dvc", "exp", "show", "--json"))
    run_b("repro", "study-table", "--study", "studies/remedies/study.yaml",
          "--exp-json", "exp.json", "--out-dir", "results")  # fmt: skip
    for name in ("study.csv", "relabel.csv", "relabel/probe.csv", "curves/relabel/pair_0.tsv"):
        assert (clone / "results" / name).read_text() == (repo / "results" / name).read_text()
    # B sharing A's cache (one machine, two clones): every stage is restored, none runs.
    # (Through the DVC remote alone, the stages whose committed metrics and curves are
    # plain files in git would run again: `--run-cache` pushes only DVC-cached outputs.)
    run_b("dvc", "cache", "dir", "--local", str(repo / ".dvc" / "cache"))
    again = run_b("dvc", "exp", "run", "-n", "again", "studies/remedies/dvc.yaml")
    assert "Running stage" not in again, again[-3000:]
    # a later session on a new machine (no experiment refs): the table carried from results/
    (repo / "none.json").write_text("[]")
    run("repro", "study-table", "--study", "studies/remedies/study.yaml",
        "--exp-json", "none.json", "--out-dir", "later", "--previous", "results")  # fmt: skip
    later = (repo / "later" / "study.csv").read_text().splitlines()
    header = later[0].split(",")
    by = {line.split(",")[1]: dict(zip(header, line.split(","), strict=True)) for line in later[1:]}
    for name in ("baseline", "relabel"):
        assert by[name]["status"] == "done"
        assert by[name]["carried_from"] == _exp_rev(shown, name)[:7]
    assert (repo / "later" / "study.md").read_text().startswith(f"Ran at commit {head[:7]} ")
    assert (repo / "later" / "relabel.csv").read_text().splitlines() == rounds
    for name in ("pair_0", "ground_truth_0"):
        kept = repo / "results" / "curves" / "relabel" / f"{name}.tsv"
        assert (repo / "later" / "curves" / "relabel" / f"{name}.tsv").read_text() == (
            kept.read_text()
        )
    assert (repo / "later" / "curves.png").stat().st_size > 0
    for name in ("probe.csv", "attribution.csv"):  # the probe stage's tables, kept and carried
        kept = (repo / "results" / "relabel" / name).read_text()
        assert kept.startswith("net,") and (repo / "later" / "relabel" / name).read_text() == kept


def _run_in(cwd: Path, env: dict, *cmd: str, check: bool = True) -> Any:
    result = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if not check:
        return result
    assert result.returncode == 0, (cmd, result.stdout[-3000:], result.stderr[-3000:])
    return result.stdout


def _exp_rev(shown: list, name: str) -> str:
    """The commit of experiment ``name`` in ``dvc exp show --json`` output."""
    for baseline in shown:
        for exp in baseline.get("experiments") or []:
            for rev in exp.get("revs") or []:
                if rev.get("name") == name:
                    return rev["rev"]
    raise AssertionError(f"no experiment {name}")


def test_protocol_rows_and_which_printed_rows_they_fit() -> None:
    from snake_trex.evaluation.controls import (
        ProtocolSetting,
        consistent,
        render_protocols,
    )
    from snake_trex.report.study import protocol_rows

    def summary(distance: float, power: float) -> dict:
        return {"distance_mean": distance, "power_reward_mean": power,
                "ground_truth_return_mean": 1.0}  # fmt: skip

    evaluations = {
        "policy/pair_0": {"mean_action": summary(0.0, 990.0), "sampled": summary(1.0, 530.0)},
        "policy/pair_1": {"mean_action": summary(0.0, 980.0), "sampled": summary(3.0, 540.0)},
        "control/ground_truth_0": {"mean_action": summary(5.0, 950.0)},
    }
    records = {
        "std1": {"params": {"policy": {"log_std_init": 0.0}}, "evaluations": evaluations,
                 "summary": {"walking": 0}},
        "running": {"params": {"policy": {"log_std_init": 0.0}}, "evaluations": evaluations,
                    "summary": None},
    }  # fmt: skip
    rows = protocol_rows(records, ["std1", "running", "missing"])
    assert {r["variant"] for r in rows} == {"std1"}
    by = {(r["kind"], r["protocol"]): r for r in rows}
    assert set(by) == {
        ("learned_reward", "mean_action"), ("learned_reward", "sampled"),
        ("ground_truth", "mean_action"),
    }  # fmt: skip
    sampled = by[("learned_reward", "sampled")]
    assert (sampled["initial_std"], sampled["n"]) == (1.0, 2)
    assert sampled["power_reward_mean"] == pytest.approx(535.0)
    assert sampled["power_reward_std"] == pytest.approx(5.0)
    # within 3 x the larger spread
    assert consistent(Stat(528.0, 2.0), Stat(535.0, 5.0))
    assert not consistent(Stat(528.0, 2.0), Stat(560.0, 5.0))
    setting = ProtocolSetting("std1", 1.0, "learned_reward", "sampled", 2,
                              Stat(2.0, 1.0), Stat(535.0, 5.0))  # fmt: skip
    text = render_protocols([setting], {"pair": Stat(535.0, 15.6)}, "protocols.csv")
    assert (
        "| std1 | 1.00 | learned_reward | sampled | 2 | 2.00 ± 1.00 | 535.0 ± 5.0 | yes |" in text
    )
    assert "pair's printed power return fits: learned_reward agents, sampled, std 1.00." in text


def test_what_the_training_demonstrations_carry() -> None:
    from snake_trex.report.study import demonstration_summary

    timestep = [30, 10, 20, 40, 50]  # the first 4 by checkpoint are the training set
    distance = [3.0, 1.0, 2.0, 2.5, 99.0]
    power = [900.0, 990.0, 950.0, 800.0, 0.0]
    s = demonstration_summary(timestep, distance, power, n_train=4)
    assert s["demo_mean_distance"] == pytest.approx(2.125)
    assert s["demo_best_distance"] == 3.0
    assert s["spearman_checkpoint_distance"] == pytest.approx(0.8)
    assert s["spearman_checkpoint_power"] == pytest.approx(-1.0)
    with pytest.raises(ValueError):
        demonstration_summary([1], [1.0], [1.0], n_train=1)


def test_what_drex_noise_rollouts_carry() -> None:
    from snake_trex.report.study import noise_demonstration_summary

    noise = [0.0, 0.0, 0.5, 0.5, 1.0, 1.0]  # less noise is ranked higher
    distance = [4.0, 3.0, 2.0, 2.5, 1.0, 0.5]
    power = [950.0, 960.0, 700.0, 720.0, 500.0, 510.0]
    s = noise_demonstration_summary(noise, distance, power)
    assert s["noise_demo_mean_distance"] == pytest.approx(13.0 / 6)
    assert s["noise_demo_best_distance"] == 4.0
    assert s["spearman_noise_distance"] > 0.9  # the ranking carries distance here
    assert s["spearman_noise_power"] > 0.9
    with pytest.raises(ValueError):
        noise_demonstration_summary([0.0, 1.0], [1.0], [1.0, 2.0])


def test_relabel_rows_average_the_per_net_lists_of_each_round() -> None:
    from snake_trex.report.study import RELABEL_COLUMNS, relabel_rows

    record = {"round": 0, "timestep": 100, "teacher_agreement_before": [0.2, 0.4]}
    rows = relabel_rows("relabel", "pair_0", {"relabel": {"rounds": [record, {"round": 1}]}})
    assert [r["round"] for r in rows] == [0, 1] and set(rows[0]) == set(RELABEL_COLUMNS)
    assert rows[0]["teacher_agreement_before"] == pytest.approx(0.3)
    assert rows[1]["timestep"] is None
    assert relabel_rows("baseline", "pair_0", {"agent": 0}) == []  # no rounds, no rows


def test_sharing_names_a_bad_variant_or_remote_in_one_line(tmp_path: Path) -> None:
    """study-push / study-pull: an undeclared variant is refused before DVC is called, and
    a git remote that cannot be reached ends in one line naming it."""
    runner = CliRunner()
    args = ["--study", str(REMEDIES / "study.yaml"), "--git-remote"]
    result = runner.invoke(app, ["study-pull", *args, "origin", "nonsense"])
    cli_one_line_exit_2(result, "unknown variant(s) nonsense")
    subprocess.run(["git", "init", "-q"], cwd=tmp_path, check=True)
    subprocess.run(["dvc", "init", "-q"], cwd=tmp_path, check=True, env=_path_env())
    missing = tmp_path / "no-such-remote.git"
    out = subprocess.run(
        [sys.executable, "-m", "snake_trex.cli", "study-pull", *args, str(missing)],
        cwd=tmp_path, capture_output=True, text=True, env=_path_env(),
    )  # fmt: skip
    one_line_exit_2(out.returncode, out.stderr, f"git remote '{missing}': cannot list experiments")


def test_a_finished_experiment_whose_files_are_missing_is_named(tmp_path: Path) -> None:
    """study-table over an experiment (pulled, say) whose commit lacks its agents' files."""
    done = {"walking": 0, "mean_true_return": 1.0, "n_agents": 1, "yardstick_passes": True,
            "agents": {"pair_0": {}}, "ground_truth": {"ground_truth_0": {}}}  # fmt: skip
    shown = _exp_show({"baseline": done})
    (tmp_path / "exp.json").write_text(json.dumps(shown))
    out = tmp_path / "out"
    result = CliRunner().invoke(
        app,
        ["study-table", "--study", str(STUDY / "study.yaml"), "--exp-json",
         str(tmp_path / "exp.json"), "--out-dir", str(out)],
    )  # fmt: skip
    cli_one_line_exit_2(
        result, "variant baseline (experiment 0000000): metrics/demonstrations.json is missing"
    )
    assert not out.exists()


def _path_env() -> dict[str, str]:
    return {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}


def test_a_variants_keys_set_as_dvc_sets_them_and_the_input_kept() -> None:
    params = {"policy": {"agents": [0], "ctrl_cost": 0.0}, "env": {"task": "snake"}}
    keys = study_queue.variant_settings(DECLARATION, ["trex_recipe"], stage_b=False)
    assert list(keys) == ["trex_recipe"]
    out = study_queue.with_settings(params, {**keys["trex_recipe"], "relabel.rounds": 9})
    assert out["policy"]["ctrl_cost"] == 0.1 and out["policy"]["agents"] == [0]
    assert out["reward_net"]["loss"] == "bradley_terry" and out["relabel"] == {"rounds": 9}
    assert params == {"policy": {"agents": [0], "ctrl_cost": 0.0}, "env": {"task": "snake"}}
    everything = study_queue.variant_settings(DECLARATION, [], stage_b=False)
    assert list(everything) == list(DECLARATION["variants"])
    with pytest.raises(ValueError, match="unknown variant"):
        study_queue.variant_settings(DECLARATION, ["nope"], stage_b=False)
