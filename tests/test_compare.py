"""Tests of the comparison engine (snake_trex.audit.compare) and `repro compare-tables`."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from conftest import cli_one_line_exit_2
from snake_trex.audit.claims import Claim, RandomReference, evaluate_claim, load_claims
from snake_trex.audit.paper import default_paper_dir
from snake_trex.audit.random_reference import RandomNdcg
from snake_trex.audit.results import InputError
from snake_trex.audit.tolerances import (
    AbsoluteTolerance,
    ExactTolerance,
    RatioTolerance,
    RelativeTolerance,
    ReportOnlyTolerance,
    StatisticalTolerance,
    judge_cell,
    load_tolerances,
)
from snake_trex.cli import app
from snake_trex.pipeline.provenance import collect_provenance, write_provenance
from snake_trex.report.tables import Table, read_table_csv, write_table

PAPER = default_paper_dir()
runner = CliRunner()
J = "a justification long enough"


def _tables() -> dict[str, Table]:
    cols = ["Number of trajectories", "Best", "Worst", "Random", "Pair", "Triplet", "Naive Triplet"]
    t = Table(
        "table_5_2",
        cols,
        [
            ("Mean", [10.0, 1.0, 0.5, 0.8, 0.7, 0.9, 0.6]),
            ("Span", [10.0, 1.0, 0.5, 0.8, 0.1, 0.02, 0.3]),
        ],
        "Row",
        {("Mean", c): "0.70" for c in cols} | {("Span", "Pair"): "0.1"},
    )
    return {"table_5_2": t}


def _judge(tol, printed: float, text: str, regen: float, **kw):
    tables = _tables()
    return judge_cell(
        tol,
        printed,
        text,
        regen,
        table="table_5_2",
        row=kw.get("row", "Mean"),
        column=kw.get("column", "Pair"),
        paper=tables,
        regen_table=tables["table_5_2"],
        random_ndcg=kw.get("random_ndcg", RandomNdcg()),
    )


# ------------------------------------------------------------------ tolerance kinds


def test_exact_uses_printed_precision() -> None:
    tol = ExactTolerance(kind="exact", justification=J)
    assert _judge(tol, 0.721, "0.7210", 0.72104)[0] == "pass"
    assert _judge(tol, 0.721, "0.7210", 0.72106)[0] == "fail"
    assert _judge(tol, 1.0, "1.0", 0.96)[0] == "pass"  # printed with one decimal
    assert _judge(tol, 1.0, "1.0", 0.94)[0] == "fail"


def test_absolute_from_printed_cell_with_rounding() -> None:
    tol = AbsoluteTolerance(kind="absolute", atol_from={"row": "Span"}, justification=J)
    verdict, text, _ = _judge(tol, 0.7, "0.70", 0.805)  # bound 0.1 + 0.005
    assert verdict == "pass" and "printed Span 0.1" in text
    assert _judge(tol, 0.7, "0.70", 0.806)[0] == "fail"
    assert _judge(tol, 0.7, "0.70", 0.594)[0] == "fail"
    scaled = AbsoluteTolerance(
        kind="absolute",
        atol_from={"row": "Span", "multiplier": 2},
        include_rounding=False,
        justification=J,
    )
    assert _judge(scaled, 0.7, "0.70", 0.9)[0] == "pass"
    assert _judge(scaled, 0.7, "0.70", 0.901)[0] == "fail"
    fixed = AbsoluteTolerance(kind="absolute", atol=0.01, include_rounding=False, justification=J)
    assert _judge(fixed, 0.7, "0.70", 0.709)[0] == "pass"
    assert _judge(fixed, 0.7, "0.70", 0.711)[0] == "fail"
    with pytest.raises(ValueError, match="exactly one of atol"):
        AbsoluteTolerance(kind="absolute", justification=J)


def test_relative_and_ratio() -> None:
    rel = RelativeTolerance(kind="relative", rtol=0.1, include_rounding=False, justification=J)
    assert _judge(rel, 100.0, "100", 109.9)[0] == "pass"
    assert _judge(rel, 100.0, "100", 89.0)[0] == "fail"
    ratio = RatioTolerance(kind="ratio", min_ratio=0.5, max_ratio=4.0, justification=J)
    assert _judge(ratio, 2.0, "2.0", 7.9)[0] == "pass"
    assert _judge(ratio, 2.0, "2.0", 8.1)[0] == "fail"
    assert _judge(ratio, 2.0, "2.0", 0.9)[0] == "fail"
    assert _judge(ratio, 0.0, "0.0", 0.9)[0] == "report"
    with pytest.raises(ValueError, match="min_ratio <= 1 <= max_ratio"):
        RatioTolerance(kind="ratio", min_ratio=2, max_ratio=4, justification=J)


def test_statistical_judges_the_printed_value() -> None:
    # A fake sampler: "NDCG" uniform on [0.5, 0.9] for any N.
    fake = RandomNdcg(lambda n, count, seed: np.random.default_rng(seed).uniform(0.5, 0.9, count))
    tol = StatisticalTolerance(
        kind="statistical", coverage=0.99, n_permutations=20000, seed=1, justification=J
    )
    kw = {"column": "Random", "random_ndcg": fake}
    verdict, text, detail = _judge(tol, 0.85, "0.85", 0.123, **kw)
    assert verdict == "pass" and "N=10" in text and "E[random NDCG]" in detail
    assert _judge(tol, 0.95, "0.95", 0.7, **kw)[0] == "fail"  # regenerated value irrelevant
    assert _judge(tol, 0.45, "0.45", 0.7, **kw)[0] == "fail"


def test_statistical_with_real_random_ndcg() -> None:
    from snake_trex.evaluation import metrics

    tol = StatisticalTolerance(
        kind="statistical", coverage=0.99, n_permutations=5000, seed=3, justification=J
    )
    rnd = RandomNdcg()
    worst = metrics.worst_ndcg(10)
    assert _judge(tol, worst, f"{worst:.4f}", 0.8, column="Random", random_ndcg=rnd)[0] == "fail"
    lo, hi, mean = rnd.interval(10, 0.99, 5000, 3)
    assert worst < lo < mean < hi < 1.0
    assert _judge(tol, mean, f"{mean:.4f}", 0.8, column="Random", random_ndcg=rnd)[0] == "pass"


def test_report_only_never_fails() -> None:
    tol = ReportOnlyTolerance(kind="report_only", justification=J)
    assert _judge(tol, 0.7, "0.70", 123.0)[0] == "report"


# ------------------------------------------------------------------ claims language


def _claim(assertion: dict) -> Claim:
    return Claim.model_validate(
        {
            "id": "c",
            "section": "5.1",
            "quote": "a quote of the thesis",
            "reading": "a reading x",
            "assert": assertion,
        }
    )


REF = RandomReference(n_permutations=2000, seed=0)


def test_claim_argmax_argmin_strict() -> None:
    tables = _tables()
    sel = {"table": "table_5_2", "row": "Mean", "columns": ["Pair", "Triplet", "Naive Triplet"]}
    assert (
        evaluate_claim(_claim({"argmax": sel, "expect": "Triplet"}), tables, RandomNdcg(), REF)[0]
        == "pass"
    )
    assert (
        evaluate_claim(_claim({"argmax": sel, "expect": "Pair"}), tables, RandomNdcg(), REF)[0]
        == "fail"
    )
    assert (
        evaluate_claim(
            _claim({"argmin": sel, "expect": "Naive Triplet"}), tables, RandomNdcg(), REF
        )[0]
        == "pass"
    )
    tied = {"table_5_2": tables["table_5_2"].with_cell("Mean", "Pair", 0.9)}
    verdict, _ = evaluate_claim(
        _claim({"argmax": sel, "expect": "Triplet"}), tied, RandomNdcg(), REF
    )
    assert verdict == "fail"  # a tie is not "the highest"


def test_claim_comparisons_and_expressions() -> None:
    tables = _tables()
    cell = lambda c: {"cell": ["table_5_2", "Mean", c]}  # noqa: E731
    ok = {
        "all": [
            {"lhs": cell("Triplet"), "op": ">", "rhs": cell("Pair")},
            {"lhs": {"abs_diff": [cell("Pair"), cell("Triplet")]}, "op": "<", "rhs": 0.21},
            {
                "lhs": {"sub": [cell("Best"), cell("Triplet")]},
                "op": "<=",
                "rhs": {"mul": [0.5, {"sub": [cell("Best"), cell("Random")]}]},
            },
            {"lhs": {"max": [cell("Pair"), 0.75]}, "op": ">=", "rhs": 0.75},
            {
                "lhs": {
                    "min_of": {"table": "table_5_2", "rows": ["Mean", "Span"], "columns": ["Pair"]}
                },
                "op": "<",
                "rhs": 0.11,
            },
        ]
    }
    verdict, detail = evaluate_claim(_claim(ok), tables, RandomNdcg(), REF)
    assert verdict == "pass", detail
    assert "table_5_2[Mean, Triplet]=0.9" in detail
    bad = {
        "any": [
            {"lhs": cell("Pair"), "op": ">", "rhs": 0.7},
            {"lhs": cell("Pair"), "op": "<", "rhs": 0.7},
        ]
    }
    assert evaluate_claim(_claim(bad), tables, RandomNdcg(), REF)[0] == "fail"
    missing = {
        "lhs": {"cell": ["table_5_2", "Mean", "Pair"]},
        "op": ">",
        "rhs": {"cell": ["table_5_1", "Mean", "Pair"]},
    }
    verdict, detail = evaluate_claim(_claim(missing), tables, RandomNdcg(), REF)
    assert verdict == "missing" and "table_5_1/Mean/Pair" in detail


def test_claim_random_quantile_mean_of_seeds() -> None:
    tables = _tables()
    rnd = RandomNdcg()
    q = {
        "random_quantile": {
            "n": {"cell": ["table_5_2", "Mean", "Number of trajectories"]},
            "q": 0.995,
            "mean_of": 3,
        }
    }
    single = rnd.quantile(10, 0.995, 2000, 0, 1)
    averaged = rnd.quantile(10, 0.995, 2000, 0, 3)
    assert averaged < single  # the mean of 3 random rankings varies less
    claim = _claim({"lhs": {"cell": ["table_5_2", "Mean", "Triplet"]}, "op": ">", "rhs": q})
    verdict, detail = evaluate_claim(claim, tables, rnd, REF)
    assert verdict == ("pass" if averaged < 0.9 else "fail")
    assert "mean NDCG of 3 random rankings (N=10)" in detail


def test_claims_file_rejects_unknown_cells_and_eval(tmp_path: Path) -> None:
    base = yaml.safe_load((PAPER / "claims.yaml").read_text())
    bad = dict(base)
    bad["claims"] = [dict(base["claims"][0])]
    bad["claims"][0]["assert"] = {
        "lhs": {"cell": ["table_5_1", "Mean", "Quadruplet"]},
        "op": ">",
        "rhs": 0,
    }
    path = tmp_path / "claims.yaml"
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(InputError, match="unknown column 'Quadruplet'") as info:
        load_claims(path)
    assert "claims.yaml" in str(info.value)
    bad["claims"][0]["assert"] = "__import__('os').system('true')"
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(InputError, match="claims"):
        load_claims(path)
    bad["claims"] = [base["claims"][0], base["claims"][0]]
    path.write_text(yaml.safe_dump(bad))
    with pytest.raises(InputError, match="duplicate claim id"):
        load_claims(path)


@pytest.mark.parametrize(
    ("mutate", "problem"),
    [
        (
            lambda d: d["tables"]["table_5_1"]["rules"][0].update(kind="fuzzy"),
            "tables.table_5_1.rules.0",
        ),
        (lambda d: d["tables"]["table_5_1"]["rules"][0].pop("justification"), "justification"),
        (lambda d: d["tables"]["table_5_1"]["rules"][0].update(columns=["Nope"]), "unknown column"),
        (lambda d: d["tables"].pop("table_A_7"), "no tolerances for"),
        (lambda d: d["tables"].update(table_9_9=d["tables"]["table_5_1"]), "unknown table"),
        (
            lambda d: d["tables"]["table_5_1"]["rules"][4].update(atol_from={"row": "Median"}),
            "atol_from",
        ),
    ],
)
def test_tolerance_file_validation(tmp_path: Path, mutate, problem: str) -> None:
    from snake_trex.audit.results import load_table_dir

    data = yaml.safe_load((PAPER / "tolerances.yaml").read_text())
    mutate(data)
    path = tmp_path / "tolerances.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError, match=problem) as info:
        load_tolerances(path, load_table_dir(PAPER, "paper"))
    assert "tolerances.yaml" in str(info.value)


# ------------------------------------------------------------------ the CLI


@pytest.fixture
def regen(tmp_path: Path) -> Path:
    """A regenerated-tables directory that is a copy of the printed tables + provenance."""
    out = tmp_path / "tables"
    out.mkdir()
    for csv_path in PAPER.glob("table_*.csv"):
        if csv_path.stem in ("table_A_1", "table_A_2", "table_A_3"):
            continue
        shutil.copy(csv_path, out / csv_path.name)
    params = tmp_path / "params.yaml"
    params.write_text("seed: 0\n")
    write_provenance(out / "provenance.json", collect_provenance(params, "tables", 1.5))
    return out


def _set_cell(directory: Path, name: str, row: str, column: str, value: float | str) -> None:
    path = directory / f"{name}.csv"
    table = read_table_csv(path)
    if isinstance(value, str):
        text = path.read_text().splitlines()
        header = text[0].split(",")
        j = header.index(column)
        for i, line in enumerate(text):
            cells = line.split(",")
            if cells[0] == row:
                cells[j] = value
                text[i] = ",".join(cells)
        path.write_text("\n".join(text) + "\n")
        return
    write_table(table.with_cell(row, column, value), path)


def _invoke(regen_dir: Path, *extra: str):
    return runner.invoke(
        app,
        [
            "compare-tables",
            "--paper-dir",
            str(PAPER),
            "--regenerated-dir",
            str(regen_dir),
            "--tolerances",
            str(PAPER / "tolerances.yaml"),
            "--claims",
            str(PAPER / "claims.yaml"),
            *extra,
        ],
    )


def test_cli_within_tolerance_exits_0(regen: Path) -> None:
    result = _invoke(regen)
    assert result.exit_code == 0, result.output
    assert "PASS" in result.output
    assert "params_sha256" in result.output  # provenance printed at the top
    assert result.output.index("Provenance") < result.output.index("Cells")


def test_cli_moved_inside_tolerance_still_passes(regen: Path) -> None:
    paper = read_table_csv(PAPER / "table_5_4.csv")
    mean, std = paper.get("Mean", "NaiveTripletnet"), paper.get("Std", "NaiveTripletnet")
    _set_cell(regen, "table_5_4", "Mean", "NaiveTripletnet", mean + 3.0 * std)  # bound 3.2556 std
    result = _invoke(regen, "--format", "json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["passed"] is True


def test_cli_one_cell_out_of_tolerance_exits_1_and_names_it(regen: Path) -> None:
    paper = read_table_csv(PAPER / "table_5_4.csv")
    mean, std = paper.get("Mean", "NaiveTripletnet"), paper.get("Std", "NaiveTripletnet")
    _set_cell(regen, "table_5_4", "Mean", "NaiveTripletnet", mean + 3.5 * std)
    result = _invoke(regen)
    assert result.exit_code == 1, result.output
    assert "FAIL table_5_4 / Mean / NaiveTripletnet" in result.output
    assert result.output.count("FAIL table_") == 1  # nothing else fails


def test_cli_claim_failure_exits_1_and_names_claim(regen: Path) -> None:
    # An agent row is report-only as a cell, but the 1 m claim of chapter 5 sees it.
    _set_cell(regen, "table_5_4", "g_2", "Tripletnet", 0.5)
    result = _invoke(regen, "--format", "markdown")
    assert result.exit_code == 1
    assert "FAIL claim every_agent_moves_one_meter" in result.output
    assert "FAIL table_" not in result.output


def test_cli_missing_regenerated_cell_exits_1(regen: Path) -> None:
    _set_cell(regen, "table_5_1", "Mean", "Worst", "")
    result = _invoke(regen)
    assert result.exit_code == 1
    assert "MISSING table_5_1 / Mean / Worst" in result.output


def test_cli_no_fail_writes_report_and_exits_0(regen: Path, tmp_path: Path) -> None:
    _set_cell(regen, "table_5_1", "Mean", "Worst", 0.5)
    report = tmp_path / "repro" / "comparison.md"
    result = _invoke(regen, "--no-fail", "--format", "markdown", "--output", str(report))
    assert result.exit_code == 0, result.output
    text = report.read_text()
    assert text.startswith("# Thesis tables vs regenerated tables")
    assert "FAIL table_5_1 / Mean / Worst" in text
    assert "## Thesis self-audit" in text and "within_rounding" in text
    assert "git_commit" in text


def test_cli_json_output_file(regen: Path, tmp_path: Path) -> None:
    out = tmp_path / "report.json"
    result = _invoke(regen, "--format", "json", "--output", str(out))
    assert result.exit_code == 0
    data = json.loads(out.read_text())
    assert data["passed"] is True
    assert {c["verdict"] for c in data["cells"]} == {"pass", "report"}
    assert data["provenance"]["stage"] == "tables"


@pytest.mark.parametrize(
    ("damage", "names"),
    [
        (lambda d: (d / "table_5_3.csv").unlink(), "table_5_3.csv: file is missing"),
        (lambda d: (d / "table_A_5.csv").write_text(""), "table_A_5.csv: file is empty"),
        (lambda d: _set_cell(d, "table_5_6", "Mean", "Pairnet", "0.9x"), "table_5_6.csv: line 2"),
        (
            lambda d: (d / "table_5_2.csv").write_text("Row,Best\nMean,1.0\n"),
            "table_5_2.csv: missing column",
        ),
        (lambda d: (d / "provenance.json").write_text("{not json"), "provenance.json"),
        (lambda d: shutil.rmtree(d), "regenerated tables directory is missing"),
    ],
)
def test_cli_missing_or_malformed_input_exits_2(regen: Path, damage, names: str) -> None:
    damage(regen)
    result = _invoke(regen, "--no-fail")  # --no-fail does not hide broken inputs
    cli_one_line_exit_2(result, names, stream="stderr")


def test_cli_malformed_tolerances_exits_2(regen: Path, tmp_path: Path) -> None:
    bad = tmp_path / "tolerances.yaml"
    bad.write_text("version: 1\ntables: [\n")
    result = runner.invoke(
        app,
        [
            "compare-tables",
            "--paper-dir",
            str(PAPER),
            "--regenerated-dir",
            str(regen),
            "--tolerances",
            str(bad),
            "--claims",
            str(PAPER / "claims.yaml"),
        ],
    )
    cli_one_line_exit_2(result, "tolerances.yaml: not valid YAML", stream="stderr")


def test_cli_audit_thesis(tmp_path: Path) -> None:
    result = runner.invoke(app, ["audit-thesis", "--paper-dir", str(PAPER), "--format", "markdown"])
    assert result.exit_code == 0, result.output
    assert "within_rounding" in result.output and "inconsistent" not in result.output
    planted = tmp_path / "p"
    shutil.copytree(PAPER, planted)
    _set_cell(planted, "table_A_4", "0", "Pair", 0.5)
    result = runner.invoke(app, ["audit-thesis", "--paper-dir", str(planted)])
    assert result.exit_code == 1
    assert "INCONSISTENT table_5_1 / Mean / Pair" in result.output
    (planted / "table_A_4.csv").unlink()
    result = runner.invoke(app, ["audit-thesis", "--paper-dir", str(planted)])
    cli_one_line_exit_2(result, "table_A_4.csv", stream="stderr")


def test_provenance_record(tmp_path: Path) -> None:
    from snake_trex.pipeline.provenance import REQUIRED_KEYS, read_provenance, sidecar_path

    params = tmp_path / "params.yaml"
    params.write_text("a: 1\n")
    info = collect_provenance(params, "ndcg", 2.25)
    for key in REQUIRED_KEYS:
        assert key in info
    assert info["versions"]["python"].count(".") == 2
    assert set(info["versions"]) >= {"mujoco", "gymnasium", "stable-baselines3", "torch", "dvc"}
    assert len(info["params_sha256"]) == 64
    assert collect_provenance(tmp_path / "none.yaml", "x", 0)["params_sha256"] == "missing"
    path = sidecar_path(tmp_path / "metrics.json")
    assert path.name == "metrics.json.provenance.json"
    write_provenance(path, info)
    assert read_provenance(path) == json.loads(json.dumps(info))
    path.write_text("{}")
    with pytest.raises(ValueError, match="lacks key"):
        read_provenance(path)


def test_provenance_records_what_decides_the_kernels(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    # issue 29, item 4: the CPU's ISA flags, torch's capability and BLAS, numpy's BLAS
    # and the variables that restrict them decide whether another machine gives the bytes
    import torch  # noqa: F401 (loaded, as in every stage that trains)

    from snake_trex.pipeline.provenance import KERNEL_CPU_FLAGS, KERNEL_ENV_VARS

    monkeypatch.setenv("MKL_CBWR", "COMPATIBLE")
    monkeypatch.delenv("ONEDNN_MAX_CPU_ISA", raising=False)
    kernels = collect_provenance(tmp_path / "none.yaml", "x", 0)["kernels"]
    assert kernels["env"]["MKL_CBWR"] == "COMPATIBLE"
    assert kernels["env"]["ONEDNN_MAX_CPU_ISA"] == "unset"
    assert set(kernels["env"]) == set(KERNEL_ENV_VARS)
    flags = kernels["cpu_flags"]
    assert set(flags) == set(KERNEL_CPU_FLAGS) and all(isinstance(v, bool) for v in flags.values())
    cpuinfo = Path("/proc/cpuinfo").read_text(encoding="utf-8")
    assert flags["avx2"] == (" avx2" in cpuinfo)
    assert kernels["torch"]["cpu_capability"] in {"DEFAULT", "AVX2", "AVX512", "ZVECTOR", "NO AVX"}
    assert kernels["torch"]["blas"] != ""
    assert any(lib["internal_api"] for lib in kernels["numpy_blas"])
    assert isinstance(kernels["numpy_simd"], list)
    json.dumps(kernels)  # it goes into every sidecar


def test_git_commit_is_dirty_for_code_not_for_pipeline_outputs(tmp_path: Path) -> None:
    # A run rewrites the committed dvc.lock and repro/ while later stages record their
    # provenance; that is still HEAD's code. A changed source file is not.
    import subprocess

    from snake_trex.pipeline.provenance import PIPELINE_OUTPUTS, git_commit

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-c", "user.name=t", "-c", "user.email=t@t", *args],
            cwd=tmp_path,
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()

    git("init", "-q")
    tracked = [tmp_path / "code.py", tmp_path / "sub" / "params.yaml"]
    tracked += [tmp_path / out / "x.csv" for out in PIPELINE_OUTPUTS if out != "dvc.lock"]
    tracked.append(tmp_path / "dvc.lock")
    for path in tracked:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text("0\n")
    git("add", ".")
    git("commit", "-q", "-m", "init")
    head = git("rev-parse", "HEAD")
    assert git_commit(tmp_path / "sub") == head
    for path in tracked[2:]:
        path.write_text("1\n")
    (tmp_path / "untracked.txt").write_text("new\n")
    assert git_commit(tmp_path / "sub") == head
    tracked[0].write_text("1\n")
    assert git_commit(tmp_path / "sub") == f"{head}-dirty"


def test_left_out_agent_is_reported_not_failed(regen: Path) -> None:
    # The pipeline leaves agents that moved < 1 m out (chapter 5): empty agent cells are
    # report-only, and min_of in the 1 m claim skips them.
    _set_cell(regen, "table_5_4", "g_0", "Tripletnet", "")
    result = _invoke(regen, "--format", "json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    cell = next(
        c
        for c in data["cells"]
        if (c["table"], c["row"], c["column"]) == ("table_5_4", "g_0", "Tripletnet")
    )
    assert cell["verdict"] == "report" and cell["detail"] == "no regenerated value"
    claim = next(c for c in data["claims"] if c["id"] == "every_agent_moves_one_meter")
    assert claim["verdict"] == "pass"
    # A judged cell left empty is a failure ("missing").
    _set_cell(regen, "table_5_4", "Mean", "Tripletnet", "")
    assert _invoke(regen).exit_code == 1
