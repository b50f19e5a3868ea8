"""Tests of snake_trex.report.tables: layout, CSV validation, atomic writes, summaries, builders."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from snake_trex.report.builders import (
    build_correlation_tables,
    build_ndcg_tables,
    build_policy_tables,
    summary_rows,
    summary_statistics,
)
from snake_trex.report.tables import (
    AGENT_ROWS,
    TABLE_SPECS,
    Table,
    TableFileError,
    decimals_of,
    parse_cell,
    read_table_csv,
    table_to_markdown,
    write_table,
)

HEADER_5_5 = "Row,Number of trajectories,Pairnet,Tripletnet,NaiveTripletnet\n"


def _write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / f"{name}.csv"
    path.write_text(text, encoding="utf-8")
    return path


# ------------------------------------------------------------------ parsing


def test_decimals_and_cells() -> None:
    assert decimals_of("0.7210") == 4
    assert decimals_of("1.0") == 1
    assert decimals_of("200") == 0
    assert decimals_of("3e-4") == 4
    assert parse_cell(" - ") is None
    assert parse_cell("_") is None
    assert parse_cell("") is None
    assert parse_cell("0.5") == 0.5
    with pytest.raises(ValueError, match="non-numeric"):
        parse_cell("0.0.8921")
    with pytest.raises(ValueError, match="non-finite"):
        parse_cell("nan")


def test_read_valid_table_keeps_text_and_order(tmp_path: Path) -> None:
    # Columns in another order are put into the spec's order.
    path = _write(
        tmp_path,
        "table_5_5",
        "Row,Pairnet,Number of trajectories,Tripletnet,NaiveTripletnet\n"
        "Mean,0.5,10,0.25,-\nSpan,0.1000,10,0.0,0.2\n",
    )
    table = read_table_csv(path)
    assert table.columns == list(TABLE_SPECS["table_5_5"].columns)
    assert table.get("Mean", "Pairnet") == 0.5
    assert table.get("Mean", "NaiveTripletnet") is None
    assert table.decimals("Span", "Pairnet") == 4
    assert table.get("Mean", "Number of trajectories") == 10


@pytest.mark.parametrize(
    ("content", "problem"),
    [
        ("", "file is empty"),
        ("\n\n", "file is empty"),
        (HEADER_5_5, "no data rows"),
        (HEADER_5_5 + "Mean,200,0.1,0.2\n", "ragged row"),
        (HEADER_5_5 + "Mean,200,0.1,0.2,0.3,0.4\n", "ragged row"),
        (HEADER_5_5 + "Mean,200,0.1,abc,0.3\n", "non-numeric"),
        (HEADER_5_5 + "Mean,200,0.1,0.2,0.3\nMean,200,0.1,0.2,0.3\n", "duplicate row"),
        (HEADER_5_5 + ",200,0.1,0.2,0.3\n", "empty row label"),
        ("Row,Number of trajectories,Pairnet,Tripletnet\nMean,1,2,3\n", "missing column"),
        (
            "Row,Number of trajectories,Pairnet,Tripletnet,NaiveTripletnet,Extra\nMean,1,2,3,4,5\n",
            "unknown column",
        ),
        ("Row\nMean\n", "label column and at least one"),
    ],
)
def test_malformed_tables_name_file_and_problem(tmp_path: Path, content: str, problem: str) -> None:
    path = _write(tmp_path, "table_5_5", content)
    with pytest.raises(TableFileError, match=problem) as info:
        read_table_csv(path)
    assert "table_5_5.csv" in str(info.value)
    assert isinstance(info.value, ValueError)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(TableFileError, match="file is missing") as info:
        read_table_csv(tmp_path / "table_5_1.csv")
    assert "table_5_1.csv" in str(info.value)


# ------------------------------------------------------------------ writing


def test_write_then_read_roundtrip_full_precision(tmp_path: Path) -> None:
    table = Table(
        "table_5_5",
        list(TABLE_SPECS["table_5_5"].columns),
        [("Mean", [200.0, 1 / 3, math.pi / 4, None]), ("Span", [200.0, 0.1, 0.2, 0.3])],
    )
    csv_path, md_path = tmp_path / "out" / "table_5_5.csv", tmp_path / "out" / "table_5_5.md"
    write_table(table, csv_path, md_path, provenance={"git_commit": "abc"})
    back = read_table_csv(csv_path)
    assert back.rows == table.rows  # repr() round-trips floats exactly
    md = md_path.read_text()
    assert "| Mean | 200 | 0.3333 | 0.7854 | - |" in md  # thesis' printed decimals
    assert "git_commit=abc" in md
    assert "git_commit" not in csv_path.read_text()
    # Overwrite in place, no temporary files left behind.
    write_table(table.with_cell("Mean", "Pairnet", 0.5), csv_path, md_path)
    assert read_table_csv(csv_path).get("Mean", "Pairnet") == 0.5
    assert sorted(p.name for p in csv_path.parent.iterdir()) == ["table_5_5.csv", "table_5_5.md"]


def test_markdown_is_written_byte_for_byte() -> None:
    table = Table(
        "table_5_5",
        list(TABLE_SPECS["table_5_5"].columns),
        [("Mean", [200.0, 1 / 3, math.pi / 4, None]), ("Span", [200.0, 0.1, 0.2, 0.3])],
    )
    assert table_to_markdown(table, {"git_commit": "abc"}) == (
        "# table_5_5: Pearson scores, predictions vs ground truth\n"
        "\n"
        "Provenance: git_commit=abc\n"
        "\n"
        "| Row | Number of trajectories | Pairnet | Tripletnet | NaiveTripletnet |\n"
        "|---|---|---|---|---|\n"
        "| Mean | 200 | 0.3333 | 0.7854 | - |\n"
        "| Span | 200 | 0.1000 | 0.2000 | 0.3000 |\n"
    )


def test_write_is_atomic_on_failure(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import os

    path = tmp_path / "table_5_5.csv"
    path.write_text("old")

    def boom(src: str, dst: str) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", boom)
    table = Table("table_5_5", list(TABLE_SPECS["table_5_5"].columns), [("Mean", [1.0] * 4)])
    with pytest.raises(OSError, match="disk full"):
        write_table(table, path)
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["table_5_5.csv"]


# ------------------------------------------------------------------ statistics


def test_summary_statistics_population_std() -> None:
    s = summary_statistics([1.0, 2.0, 3.0, 4.0])
    assert s.mean == 2.5
    assert s.span == 3.0
    assert s.max == 4.0
    assert s.std == pytest.approx(np.std([1, 2, 3, 4], ddof=0))
    assert s.std != pytest.approx(np.std([1, 2, 3, 4], ddof=1))
    assert summary_rows([None, 2.0, None, 4.0], ("Mean", "Span")) == [3.0, 2.0]
    assert summary_rows([None, None], ("Mean",)) == [None]
    with pytest.raises(ValueError, match="unknown summary"):
        summary_rows([1.0], ("Median",))
    with pytest.raises(ValueError, match="empty"):
        summary_statistics([])


@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=1, max_size=20))
def test_summary_statistics_properties(xs: list[float]) -> None:
    s = summary_statistics(xs)
    tol = 1e-9 * (1 + max(abs(x) for x in xs))
    assert min(xs) - tol <= s.mean <= max(xs) + tol
    assert s.span >= 0 and s.max == max(xs)
    assert 0 <= s.std <= s.span / 2 + tol  # population std never exceeds half the range
    assert s.std == pytest.approx(float(np.std(xs)), rel=1e-9, abs=tol)


# ------------------------------------------------------------------ builders


def test_build_ndcg_tables_layout_and_values() -> None:
    train = {
        "pair": {0: 0.9, 1: 0.95, 2: 1.0},
        "triplet": {0: 0.8, 1: 0.8, 2: 0.8},
        "naive_triplet": {0: 0.5, 1: 0.7, 2: 0.6},
    }
    test = {k: {s: v - 0.1 for s, v in d.items()} for k, d in train.items()}
    t51, t52, a4, a5 = build_ndcg_tables(
        train,
        test,
        20,
        10,
        best={20: 1.0, 10: 1.0},
        worst={20: 0.6, 10: 0.5},
        random={20: 0.8, 10: 0.7},
    )
    for table, name in (
        (t51, "table_5_1"),
        (t52, "table_5_2"),
        (a4, "table_A_4"),
        (a5, "table_A_5"),
    ):
        spec = TABLE_SPECS[name]
        assert table.name == name
        assert table.columns == list(spec.columns)
        assert table.row_labels == list(spec.rows)
        assert table.label_header == spec.label_header
    assert t51.get("Mean", "Pair") == pytest.approx(0.95)
    assert t51.get("Span", "Pair") == pytest.approx(0.1)
    assert t51.get("Span", "Naive Triplet") == pytest.approx(0.2)
    assert t52.get("Mean", "Triplet") == pytest.approx(0.7)
    # Seed-independent columns repeat their value in the Span row (thesis convention).
    assert t51.get("Span", "Worst") == 0.6
    assert t52.get("Span", "Number of trajectories") == 10
    assert a4.get("1", "Pair") == 0.95
    assert a5.get("2", "Random") == 0.7


def test_build_ndcg_tables_rejects_bad_input() -> None:
    ref = {"best": {5: 1.0}, "worst": {5: 0.5}, "random": {5: 0.7}}
    with pytest.raises(ValueError, match="unknown approach"):
        build_ndcg_tables({"pairs": {0: 1.0}}, {"pair": {0: 1.0}}, 5, 5, **ref)
    with pytest.raises(ValueError, match="table_5_2: no best NDCG for N=7"):
        build_ndcg_tables({"pair": {0: 1.0}}, {"pair": {0: 1.0}}, 5, 7, **ref)


def test_build_ndcg_tables_missing_approach_and_seed() -> None:
    ref = {"best": {5: 1.0}, "worst": {5: 0.5}, "random": {5: 0.7}}
    t51, _, a4, _ = build_ndcg_tables(
        {"pair": {0: 0.9, 1: 0.8}, "triplet": {1: 0.7}}, {"pair": {0: 1.0}}, 5, 5, **ref
    )
    assert a4.get("0", "Triplet") is None
    assert t51.get("Mean", "Triplet") == 0.7
    assert t51.get("Mean", "Naive Triplet") is None


def test_build_correlation_tables() -> None:
    pearson = {
        "pair": {0: 0.1, 1: 0.3},
        "triplet": {0: 0.5, 1: 0.5},
        "naive_triplet": {0: 0.0, 1: 1.0},
    }
    spearman = {k: {s: v / 2 for s, v in d.items()} for k, d in pearson.items()}
    t55, t56, a6, a7 = build_correlation_tables(pearson, spearman, n_trajectories=50)
    assert t55.columns == list(TABLE_SPECS["table_5_5"].columns)
    assert t55.get("Mean", "Pairnet") == pytest.approx(0.2)
    assert t55.get("Span", "NaiveTripletnet") == pytest.approx(1.0)
    assert t56.get("Mean", "NaiveTripletnet") == pytest.approx(0.25)
    assert a6.row_labels == ["0", "1"] and a7.get("1", "Tripletnet") == 0.25
    assert t55.get("Span", "Number of trajectories") == 50


def test_build_policy_tables() -> None:
    per_agent = {
        "pair": [(1.0, 500.0), (2.0, 510.0), (3.0, 520.0), (4.0, 530.0), (5.0, 540.0)],
        "triplet": [(0.5, 700.0)] * 5,
        "naive_triplet": [(2.0, 400.0), (4.0, 600.0), (2.0, 400.0), (4.0, 600.0), (3.0, 500.0)],
    }
    power, distance = build_policy_tables(per_agent, 4.0, 6.0, 800.0, 999.0)
    for table, name in ((power, "table_5_3"), (distance, "table_5_4")):
        assert table.name == name
        assert table.columns == list(TABLE_SPECS[name].columns)
        assert table.row_labels == [*AGENT_ROWS, "Mean", "Max", "Std"]
    assert distance.get("g_2", "Pairnet") == 3.0
    assert distance.get("Mean", "Pairnet") == 3.0
    assert distance.get("Std", "Pairnet") == pytest.approx(math.sqrt(2.0))  # population std
    assert power.get("Max", "NaiveTripletnet") == 600.0
    assert power.get("Std", "Tripletnet") == 0.0
    assert power.get("Mean", "tau") == 800.0 and power.get("Max", "tau") == 999.0
    assert distance.get("Mean", "tau") == 4.0 and distance.get("Max", "tau") == 6.0
    assert power.get("Std", "tau") is None and power.get("g_0", "tau") is None


def test_build_policy_tables_with_left_out_agents() -> None:
    per_agent = {
        "pair": [(1.0, 500.0), None, (3.0, 520.0)],
        "triplet": [None, None, None],
        "naive_triplet": [(2.0, 400.0)],
    }
    power, distance = build_policy_tables(per_agent, 4.0, 6.0, 800.0, 999.0)
    assert distance.row_labels == ["g_0", "g_1", "g_2", "Mean", "Max", "Std"]
    assert distance.get("g_1", "Pairnet") is None
    assert distance.get("Mean", "Pairnet") == 2.0
    assert power.get("Std", "Pairnet") == 10.0
    assert distance.get("Mean", "Tripletnet") is None
    assert distance.get("g_1", "NaiveTripletnet") is None
    assert power.get("Mean", "NaiveTripletnet") == 400.0


def test_results_page_quotes_every_table_and_verdict() -> None:
    from conftest import ROOT
    from snake_trex.audit.results import load_table_dir
    from snake_trex.report.results_page import TABLE_ORDER, render_results_page, summary_line

    printed = load_table_dir(ROOT / "paper_tables", "paper tables")
    report = "# r\n\n## Summary\n\nFAIL: cells 1 fail\n"
    assert summary_line(report) == "FAIL: cells 1 fail"
    page = render_results_page(printed, printed, printed, [("comparison.md", report)], {})
    assert "- **comparison.md**: FAIL: cells 1 fail" in page
    for name in TABLE_ORDER:
        assert f"## {name}:" in page and f"paper_tables/{name}.csv" in page
    # every printed cell appears (here the "regenerated" tables are the printed ones)
    assert page.count("| Mean |") >= 3 * 6
