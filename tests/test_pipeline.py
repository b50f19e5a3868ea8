"""End to end: real `dvc repro` of the whole DAG on the smoke profile (params/smoke.yaml)."""

from __future__ import annotations

import csv
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, repro_params, tracked_files
from snake_trex.report.tables import TABLE_SPECS

REGENERATED = [n for n in TABLE_SPECS if n not in ("table_A_1", "table_A_2", "table_A_3")]

# Every test of the smoke DAG runs on one pytest-xdist worker (`--dist loadgroup` in
# `make test`), so that the module's smoke run is made once; the other worker takes the
# calibration's and the study's pipelines and the unit tests meanwhile.
pytestmark = pytest.mark.xdist_group("smoke_dag")


@pytest.fixture(scope="module")
def smoke_repo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    repo = tmp_path_factory.mktemp("smoke")
    for name in tracked_files():
        study_pipeline = name.startswith("studies/") and name.endswith("/dvc.yaml")
        if (
            name == "dvc.lock"
            or study_pipeline
            or name.startswith(("repro/", "data/", "models/", "calibration/", "cross_task/"))
        ):
            continue  # the paper-scale run's lock and results: the smoke run makes its own;
            # the calibration pipeline and the studies have their own smoke tests
            # (test_calibration_pipeline.py, test_study.py), and `dvc status` would list them
            # (the cross-task stage, too: it reads the calibration's results)
        target = repo / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, target)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    run = lambda *cmd: subprocess.run(cmd, cwd=repo, env=env, capture_output=True, text=True)  # noqa: E731
    assert run("git", "init", "-q").returncode == 0
    repro_params(repo, "--overlay", "params/smoke.yaml", "--out", "params.yaml")
    result = run("dvc", "repro")
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    status = run("dvc", "status")
    assert "up to date" in status.stdout, status.stdout
    return repo


def _numbers(path: Path) -> list[float]:
    with path.open() as handle:
        rows = list(csv.reader(handle))
    return [float(cell) for row in rows[1:] for cell in row[1:] if cell.strip()]


@pytest.mark.slow
@pytest.mark.parametrize("name", REGENERATED)
def test_every_table_regenerated_with_finite_numbers(smoke_repo: Path, name: str) -> None:
    path = smoke_repo / "repro" / "tables" / f"{name}.csv"
    assert path.is_file()
    unfiltered = _numbers(smoke_repo / "repro" / "tables" / "unfiltered" / f"{name}.csv")
    assert unfiltered and all(math.isfinite(v) for v in unfiltered)
    assert all(math.isfinite(v) for v in _numbers(path))
    assert (smoke_repo / "repro" / "tables" / f"{name}.md").is_file()


@pytest.mark.slow
def test_figures_report_and_provenance(smoke_repo: Path) -> None:
    for n in (2, 4, 5):
        png = smoke_repo / "repro" / "figures" / f"figure_5_{n}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    report = (smoke_repo / "repro" / "comparison.md").read_text()
    assert "Provenance" in report and "params_sha256" in report
    assert (smoke_repo / "repro" / "tables" / "provenance.json").is_file()
    import json

    metrics = sorted((smoke_repo / "repro" / "metrics").rglob("*.json"))
    assert len(metrics) >= 1 + 6 + 1 + 3  # demonstrations, reward nets, ranking, agents
    for path in metrics:
        record = json.loads(path.read_text())["provenance"]
        assert record["params_sha256"] and record["versions"]["torch"], path
        assert record["wall_time_s"] >= 0


@pytest.mark.slow
def test_second_repro_does_nothing(smoke_repo: Path) -> None:
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    out = subprocess.run(["dvc", "repro"], cwd=smoke_repo, env=env, capture_output=True, text=True)
    assert out.returncode == 0
    assert "Running stage" not in out.stdout


@pytest.mark.slow
def test_committed_results_match_dvc_lock(smoke_repo: Path) -> None:
    from snake_trex.pipeline.integrity import check_results, locked_outputs

    outputs = locked_outputs(smoke_repo)
    assert "repro/tables" in outputs and "repro/comparison.md" in outputs
    assert check_results(smoke_repo) == []
    table = smoke_repo / "repro" / "tables" / "table_5_4.csv"
    original = table.read_text()
    try:
        table.write_text(original.replace("g_0", "g_9", 1))
        problems = check_results(smoke_repo)
        assert len(problems) == 1 and problems[0].startswith("repro/tables: md5")
    finally:
        table.write_text(original)


def test_this_repository_results_match_dvc_lock() -> None:
    """The committed paper-scale results are the outputs dvc.lock records (issue 6)."""
    from snake_trex.pipeline.integrity import check_results

    if not (ROOT / "dvc.lock").is_file():
        pytest.skip("no dvc.lock committed yet: the paper-scale run has not been committed")
    assert check_results(ROOT) == []


@pytest.mark.slow
def test_learned_reward_outputs(smoke_repo: Path) -> None:
    """Curves, probe, controls, the results page and the media of docs/rl.md."""
    from snake_trex.rl.curves import read_curve

    curves = sorted((smoke_repo / "repro" / "curves" / "policy").glob("*.tsv"))
    assert len(curves) == 3 * 1  # approaches x agents of the smoke profile
    for path in curves:
        curve = read_curve(path)
        assert (
            curve["timestep"].size > 0
            and (curve["learned_return"] == curve["learned_return"]).all()
        )
    ground_truth = read_curve(smoke_repo / "repro" / "curves" / "control" / "ground_truth.tsv")
    assert ground_truth["timestep"].size > 0
    probe = (smoke_repo / "repro" / "probe" / "probe.csv").read_text().splitlines()
    behaviours = 4 + 4 + 3 * 1  # fixed, demonstration groups, the agents
    assert len(probe) == 1 + 3 * 2 * behaviours
    controls = (smoke_repo / "repro" / "controls.md").read_text()
    assert "## Summary" in controls and "untrained_log_std_0" in controls
    results = (smoke_repo / "repro" / "results.md").read_text()
    assert "## table_5_4:" in results and "comparison_unfiltered.md" in results
    media = smoke_repo / "repro" / "media"
    assert (media / "snake_model.png").read_bytes()[:4] == b"\x89PNG"
    for name in ("best_demonstration.gif", "agent_pair_0.gif", "agent_naive_triplet_0.gif"):
        assert (media / name).read_bytes()[:3] == b"GIF"
    for name in ("curves_pair.png", "reward_probe.png"):
        assert (smoke_repo / "repro" / "figures" / name).read_bytes()[:4] == b"\x89PNG"


@pytest.mark.slow
def test_listwise_extension_page(smoke_repo: Path) -> None:
    """Issue 27, item 6: the thesis' approaches with the listwise loss, nets only, on a page
    of their own: its thesis-loss rows are the regenerated tables' cells of every net, each
    listwise net has its thesis net's tuples, and nothing of it is in the thesis' tables or
    their audit."""
    import json

    from snake_trex.config import load_params
    from snake_trex.report.tables import NDCG_COLUMN_NAMES, NET_COLUMN_NAMES, read_table_csv

    p = load_params(smoke_repo / "params.yaml")
    assert p.extension_listwise is not None
    approaches, seeds = p.extension_listwise.approaches, p.reward_net.seeds
    extension = smoke_repo / "repro" / "extension"
    page = (extension / "listwise.md").read_text()
    assert page.count("(beside table_5_") == 4 and "Kendall" in page
    with (extension / "listwise.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 5 * len(approaches) * 2 * (len(seeds) + 2)
    values = {(r["metric"], r["approach"], r["loss"], r["row"]): float(r["value"]) for r in rows}
    assert all(math.isfinite(v) for v in values.values())
    for name, metric in (
        ("table_5_1", "ndcg_train"),
        ("table_5_2", "ndcg_test"),
        ("table_5_5", "pearson_train"),
        ("table_5_6", "spearman_train"),
    ):
        table = read_table_csv(smoke_repo / "repro" / "tables" / "unfiltered" / f"{name}.csv")
        names = NDCG_COLUMN_NAMES if metric.startswith("ndcg") else NET_COLUMN_NAMES
        for approach in approaches:
            for row in ("Mean", "Span"):
                cell = table.get(row, names[approach])
                assert values[(metric, approach, p.reward_net.loss, row)] == cell, (name, row)
    for approach in approaches:
        for seed in seeds:
            net = f"{approach}_{seed}.json"
            listwise = json.loads((extension / "listwise" / "reward" / net).read_text())
            thesis = json.loads((smoke_repo / "repro" / "metrics" / "reward" / net).read_text())
            assert (thesis["loss"], listwise["loss"]) == ("thesis_bce", "plackett_luce")
            assert listwise["n_tuples"] == thesis["n_tuples"]
            assert listwise["provenance"]["stage"] == "reward_net_listwise"
    audited = [
        *(smoke_repo / "repro" / "tables").rglob("*.*"),
        *(smoke_repo / "repro" / name for name in ("comparison.md", "comparison_unfiltered.md")),
        smoke_repo / "repro" / "results.md",
    ]
    for path in audited:
        text = path.read_text()
        assert "plackett" not in text and "listwise" not in text, path


def _env() -> dict[str, str]:
    return {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}


def _clone(source: Path, target: Path, with_results: bool) -> None:
    """What `git clone` of the committed state gives: tracked files (with the .gitignore
    files DVC writes beside its outputs), no DVC cache and no DVC-tracked outputs."""
    for path in source.rglob("*"):
        rel = path.relative_to(source)
        top = rel.parts[0]
        dvc_output = top in ("data", "models") and rel.name != ".gitignore"
        if path.is_dir() or top == ".git" or dvc_output or rel.parts[:2] == (".dvc", "cache"):
            continue
        local = rel.parts[:2] in ((".dvc", "tmp"), (".dvc", "config.local"))  # not in git
        if local or (not with_results and top == "repro"):
            continue
        if not with_results and rel.name == "dvc.lock":
            continue
        (target / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, target / rel)
    run = lambda *cmd: subprocess.run(cmd, cwd=target, env=_env(), capture_output=True, text=True)  # noqa: E731
    assert run("git", "init", "-q").returncode == 0


@pytest.mark.slow
def test_remote_round_trip(smoke_repo: Path, tmp_path: Path) -> None:
    """push the outputs and run-cache; a fresh clone pulls them and has nothing to do."""
    run = lambda cwd, *cmd: subprocess.run(cmd, cwd=cwd, env=_env(), capture_output=True, text=True)  # noqa: E731
    remote = tmp_path / "remote"
    assert (
        run(smoke_repo, "dvc", "remote", "add", "--local", "-d", "shared", str(remote)).returncode
        == 0
    )
    pushed = run(smoke_repo, "dvc", "push", "--run-cache")
    assert pushed.returncode == 0, pushed.stderr
    clone = tmp_path / "clone"
    clone.mkdir()
    _clone(smoke_repo, clone, with_results=True)
    assert (
        run(clone, "dvc", "remote", "add", "--local", "-d", "shared", str(remote)).returncode == 0
    )
    pulled = run(clone, "dvc", "pull")
    assert pulled.returncode == 0, pulled.stderr
    status = run(clone, "dvc", "status")
    assert "up to date" in status.stdout, status.stdout
    again = run(clone, "dvc", "repro")
    assert again.returncode == 0 and "Running stage" not in again.stdout, again.stdout
    verify = run(clone, "repro", "verify-results")
    assert verify.returncode == 0, verify.stdout + verify.stderr


@pytest.mark.slow
def test_stages_spread_over_two_machines(smoke_repo: Path, tmp_path: Path) -> None:
    """Two clones share a remote and the run-cache: each runs its share of the policy
    stages and pushes; a third pulls the run-cache and assembles every agent without
    training. The smoke run is machine 1: it ran the shared upstream and pushed its
    outputs and run-cache, and its dvc.lock and committed metrics are in the clones (git);
    the workers train agents it never ran (``policy.agents: [1, 2]``)."""
    run = lambda cwd, *cmd: subprocess.run(cmd, cwd=cwd, env=_env(), capture_output=True, text=True)  # noqa: E731
    remote = tmp_path / "remote"
    assert run(smoke_repo, "dvc", "remote", "add", "--local", "spread", str(remote)).returncode == 0
    pushed = run(smoke_repo, "dvc", "push", "--run-cache", "-r", "spread")
    assert pushed.returncode == 0, pushed.stderr
    machines = []
    for name in ("a", "b", "final"):
        clone = tmp_path / name
        clone.mkdir()
        _clone(smoke_repo, clone, with_results=True)
        assert (
            run(clone, "dvc", "remote", "add", "--local", "-d", "shared", str(remote)).returncode
            == 0
        )
        (clone / "agents.yaml").write_text("policy: {agents: [1, 2]}\n")
        repro_params(clone, "--overlay", "agents.yaml", "--out", "params.yaml")
        machines.append(clone)
    a, b, final = machines
    shares = {a: ["policy@pair-1"], b: ["policy@triplet-2"]}
    for machine, stages in shares.items():
        out = run(machine, "dvc", "repro", "--pull", *stages)
        assert out.returncode == 0, out.stdout[-2000:]
        ran = {line for line in out.stdout.splitlines() if line.startswith("Running stage")}
        assert ran == {f"Running stage '{stage}':" for stage in stages}, out.stdout[-3000:]
        assert run(machine, "dvc", "push", "--run-cache").returncode == 0
    # the final machine assembles every agent: none is trained again, nothing runs
    assembled = run(final, "dvc", "repro", "--pull", *shares[a], *shares[b])
    assert assembled.returncode == 0, assembled.stdout[-3000:]
    assert "Running stage" not in assembled.stdout, assembled.stdout[-3000:]
    for stage in (*shares[a], *shares[b]):
        assert f"Stage '{stage}' is cached" in assembled.stdout, stage
    status = run(final, "dvc", "status", *shares[a], *shares[b]).stdout
    assert status.strip().endswith("up to date."), status


@pytest.mark.slow
def test_nets_finishing_in_another_order_restore_every_agent(
    smoke_repo: Path, tmp_path: Path
) -> None:
    """A second clone sharing the cache, whose nets and agents 'finished' in the reverse
    order (the .gitignore files DVC writes list them by finish order), restores every
    stage that reads them from the run-cache, with the same dep hashes: it runs none."""
    run = lambda cwd, *cmd: subprocess.run(cmd, cwd=cwd, env=_env(), capture_output=True, text=True)  # noqa: E731
    clone = tmp_path / "clone"
    clone.mkdir()
    _clone(smoke_repo, clone, with_results=False)
    for folder in ("models/reward", "models/policy", "models/control"):
        ignore = clone / folder / ".gitignore"
        ignore.write_text("".join(reversed(ignore.read_text().splitlines(keepends=True))))
    cache = str(smoke_repo / ".dvc" / "cache")
    assert run(clone, "dvc", "cache", "dir", "--local", cache).returncode == 0
    readers = ("ranking", "probe", "evaluate_policy", "evaluate_control")  # and upstream
    out = run(clone, "dvc", "repro", *readers)
    assert out.returncode == 0, out.stdout[-3000:] + out.stderr[-3000:]
    assert "Running stage" not in out.stdout, out.stdout[-3000:]
    for stage in ("policy@pair-0", "ranking", "probe", "evaluate_policy@pair-0"):
        assert f"Stage '{stage}' is cached" in out.stdout, stage

    def dep_hashes(repo: Path) -> dict:
        lock = yaml.safe_load((repo / "dvc.lock").read_text())["stages"]
        return {(s, d["path"]): d["md5"] for s, v in lock.items() for d in v.get("deps", [])}

    restored = dep_hashes(clone)
    assert restored and restored.items() <= dep_hashes(smoke_repo).items()
