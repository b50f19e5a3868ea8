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

from conftest import ROOT
from snake_trex.report.tables import TABLE_SPECS

REGENERATED = [n for n in TABLE_SPECS if n not in ("table_A_1", "table_A_2", "table_A_3")]


def _tracked_files() -> list[str]:
    out = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    return [line for line in out.stdout.splitlines() if (ROOT / line).is_file()]


@pytest.fixture(scope="module")
def smoke_repo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    repo = tmp_path_factory.mktemp("smoke")
    for name in _tracked_files():
        if name == "dvc.lock" or name.startswith(("repro/", "data/", "models/")):
            continue  # the paper-scale run's lock and results: the smoke run makes its own
        target = repo / name
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, target)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    run = lambda *cmd: subprocess.run(cmd, cwd=repo, env=env, capture_output=True, text=True)  # noqa: E731
    assert run("git", "init", "-q").returncode == 0
    merged = run("repro", "params", "--overlay", "params/smoke.yaml", "--out", "params.yaml")
    assert merged.returncode == 0, merged.stderr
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
    assert len(metrics) >= 1 + 6 + 1 + 6  # demonstrations, reward nets, ranking, agents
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
