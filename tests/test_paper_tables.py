"""The thesis' printed tables (paper_tables/): parsing, A.1-A.3 checker, self-audit,
tolerance derivations and the claims on the printed numbers.

Thesis numbers are read from paper_tables/, never written here.
"""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import pytest
import yaml
from scipy import stats

from snake_trex.audit.claims import check_claims, load_claims
from snake_trex.audit.paper import (
    HYPERPARAMETER_TABLES,
    check_hyperparameters,
    default_paper_dir,
    read_hyperparameter_table,
)
from snake_trex.audit.random_reference import RandomNdcg
from snake_trex.audit.results import AuditResult, InputError, load_table_dir
from snake_trex.audit.thesis_audit import audit_thesis
from snake_trex.audit.tolerances import load_tolerances
from snake_trex.report.builders import (
    build_correlation_tables,
    build_ndcg_tables,
    build_policy_tables,
)
from snake_trex.report.tables import (
    AGENT_ROWS,
    SUMMARY_SOURCES,
    TABLE_SPECS,
    Table,
    TableFileError,
    read_table_csv,
)

PAPER = default_paper_dir()


@pytest.fixture(scope="module")
def paper() -> dict[str, Table]:
    return load_table_dir(PAPER, "paper tables")


def _audit_index(results: list[AuditResult]) -> dict[tuple[str, str, str], AuditResult]:
    return {(a.table, a.row, a.column): a for a in results}


# ------------------------------------------------------------------ the CSVs


def test_every_table_parses_with_its_printed_layout(paper: dict[str, Table]) -> None:
    assert PAPER.name == "paper_tables" and PAPER.is_dir()
    for name, spec in TABLE_SPECS.items():
        table = paper[name]
        assert table.columns == list(spec.columns), name
        assert table.row_labels == list(spec.rows), name
        assert table.label_header == spec.label_header, name
        # Every non-empty cell keeps its printed text (digits) for the rounding logic.
        for label, cells in table.rows:
            for column, value in zip(table.columns, cells, strict=True):
                if value is not None:
                    assert float(table.text[(label, column)]) == value


def test_empty_cells_are_the_printed_dashes(paper: dict[str, Table]) -> None:
    for name in ("table_5_3", "table_5_4"):
        table = paper[name]
        assert all(table.get(r, "tau") is None for r in AGENT_ROWS)
        assert table.get("Std", "tau") is None
        assert table.get("Mean", "tau") is not None and table.get("Max", "tau") is not None
    # Every other cell is printed.
    for name in set(TABLE_SPECS) - {"table_5_3", "table_5_4"}:
        assert all(v is not None for _, cells in paper[name].rows for v in cells), name


def test_damaged_cell_reading_is_documented(paper: dict[str, Table]) -> None:
    notes = (PAPER / "NOTES.md").read_text()
    assert "0.0.8921" in notes
    assert paper["table_A_6"].text[("2", "NaiveTripletnet")] in notes


# ------------------------------------------------------------------ A.1-A.3


def _params_from_tables() -> dict:
    params: dict = {}
    for table in HYPERPARAMETER_TABLES:
        for hp in read_hyperparameter_table(PAPER / f"{table}.csv"):
            node = params
            *parents, leaf = hp.params_key.split(".")
            for part in parents:
                node = node.setdefault(part, {})
            try:
                value: object = int(hp.value)
            except ValueError:
                try:
                    value = float(hp.value)
                except ValueError:
                    value = hp.value
            node[leaf] = value
    return params


def test_hyperparameter_tables_parse() -> None:
    keys = []
    for table in HYPERPARAMETER_TABLES:
        rows = read_hyperparameter_table(PAPER / f"{table}.csv")
        assert rows, table
        keys += [hp.params_key for hp in rows]
    assert len(keys) == len(set(keys))  # each params key is claimed by one printed row
    prefixes = {k.split(".")[0] for k in keys}
    assert prefixes == {"demonstrator", "policy", "reward_net"}


def test_check_hyperparameters_accepts_matching_params() -> None:
    assert check_hyperparameters(_params_from_tables()) == []


def test_check_hyperparameters_reports_value_and_missing_key() -> None:
    params = _params_from_tables()
    params["policy"]["total_timesteps"] *= 2
    params["reward_net"]["optimizer"] = "sgd"
    del params["demonstrator"]["gae_lambda"]
    params["demonstrator"]["learning_rate"] = str(params["demonstrator"]["learning_rate"])
    problems = check_hyperparameters(params)
    assert len(problems) == 3, problems  # a numeric string still matches
    text = "\n".join(problems)
    assert "table_A_2 max_timesteps: policy.total_timesteps" in text
    assert "table_A_3 adam: reward_net.optimizer = 'sgd'" in text
    assert "table_A_1 lam: params.yaml has no key demonstrator.gae_lambda" in text


def test_check_hyperparameters_rejects_bool_and_wrong_types() -> None:
    params = _params_from_tables()
    params["demonstrator"]["n_epochs"] = True
    params["demonstrator"]["schedule"] = 1
    assert len(check_hyperparameters(params)) == 2


def test_params_yaml_matches_tables_a1_a3() -> None:
    """The paper-scale params.yaml carries every hyperparameter of tables A.1-A.3."""
    params_path = PAPER.parent / "params.yaml"
    assert params_path.is_file(), "params.yaml is missing from the repository root"
    assert check_hyperparameters(yaml.safe_load(params_path.read_text())) == []


def test_hyperparameter_table_malformed(tmp_path: Path) -> None:
    (tmp_path / "table_A_1.csv").write_text("Name,Value\nx,1\n")
    with pytest.raises(TableFileError, match="header"):
        check_hyperparameters({}, paper_dir=tmp_path)


# ------------------------------------------------------------------ the self-audit


def test_audit_of_printed_thesis_known_findings(paper: dict[str, Table]) -> None:
    results = audit_thesis(paper)
    by_verdict: dict[str, set[tuple[str, str, str]]] = {}
    for a in results:
        by_verdict.setdefault(a.verdict, set()).add((a.table, a.row, a.column))
    assert "inconsistent" not in by_verdict
    # The only summaries off in the last digit: Pairnet's Pearson Mean and Span (table 5.5
    # from A.6), both within rounding and jointly reconcilable.
    assert by_verdict["within_rounding"] == {
        ("table_5_5", "Mean", "Pairnet"),
        ("table_5_5", "Span", "Pairnet"),
        ("table_5_5", "Mean+Span (joint)", "Pairnet"),
    }
    # Span rows of the seed-independent columns repeat the value.
    expected_convention = {
        (s, "Span", c)
        for s in SUMMARY_SOURCES
        for c in TABLE_SPECS[s].columns
        if c in ("Number of trajectories", "Best", "Worst", "Random")
    }
    assert by_verdict["convention"] == expected_convention
    assert by_verdict["not_auditable"] == {
        ("table_5_3", "Mean/Max", "tau"),
        ("table_5_4", "Mean/Max", "tau"),
    }
    # Every approach column of every summary table is audited.
    index = _audit_index(results)
    for name in ("table_5_3", "table_5_4"):
        for column in ("Pairnet", "NaiveTripletnet", "Tripletnet"):
            for row in ("Mean", "Max", "Std"):
                assert index[(name, row, column)].verdict == "consistent"


def test_printed_std_is_population_std(paper: dict[str, Table]) -> None:
    index = _audit_index(audit_thesis(paper))
    for name in ("table_5_3", "table_5_4"):
        for column in ("Pairnet", "NaiveTripletnet", "Tripletnet"):
            agents = paper[name].column(column, AGENT_ROWS)
            printed = paper[name].get("Std", column)
            decimals = paper[name].decimals("Std", column)
            sample = stats.tstd(agents)  # ddof=1
            assert round(sample, decimals) != printed
            assert index[(name, "Std", column)].verdict == "consistent"


def test_audit_finds_planted_inconsistency_in_seed_table(paper: dict[str, Table]) -> None:
    # The other reading of the damaged cell "0.0.8921" in table A.6.
    planted = dict(paper)
    planted["table_A_6"] = paper["table_A_6"].with_cell("2", "NaiveTripletnet", 0.08921)
    index = _audit_index(audit_thesis(planted))
    assert index[("table_5_5", "Mean", "NaiveTripletnet")].verdict == "inconsistent"
    assert index[("table_5_5", "Span", "NaiveTripletnet")].verdict == "inconsistent"
    assert index[("table_5_5", "Mean+Span (joint)", "NaiveTripletnet")].verdict == "inconsistent"
    # Untouched columns stay as they were.
    assert index[("table_5_5", "Mean", "Tripletnet")].verdict == "consistent"


def test_audit_finds_planted_inconsistency_in_agent_rows(paper: dict[str, Table]) -> None:
    planted = dict(paper)
    value = paper["table_5_4"].get("g_1", "Tripletnet")
    assert value is not None
    planted["table_5_4"] = paper["table_5_4"].with_cell("g_1", "Tripletnet", value + 0.5)
    index = _audit_index(audit_thesis(planted))
    for row in ("Mean", "Max", "Std"):
        assert index[("table_5_4", row, "Tripletnet")].verdict == "inconsistent", row
    assert index[("table_5_4", "Mean", "Pairnet")].verdict == "consistent"


def test_audit_joint_check_catches_what_single_checks_miss() -> None:
    # Mean and Span each within rounding alone, but not together: rows 0.10, 0.20, 0.30
    # (half unit 0.005) give mean 0.2 and span 0.2; printed Mean 0.205 needs every row
    # pushed up (the lowest by >= 0.0035), printed Span 0.209 needs the lowest pushed down.
    seeds = Table(
        "table_A_6",
        ["Number of trajectories", "Pairnet", "Tripletnet", "NaiveTripletnet"],
        [(s, [3.0, v, v, v]) for s, v in (("0", 0.1), ("1", 0.2), ("2", 0.3))],
        "Seed",
        {(s, "Pairnet"): t for s, t in (("0", "0.10"), ("1", "0.20"), ("2", "0.30"))},
    )
    summary = Table(
        "table_5_5",
        seeds.columns,
        [("Mean", [3.0, 0.205, 0.2, 0.2]), ("Span", [3.0, 0.209, 0.2, 0.2])],
        "Row",
        {("Mean", "Pairnet"): "0.205", ("Span", "Pairnet"): "0.209"},
    )
    index = _audit_index(
        audit_thesis(
            {
                "table_5_5": summary,
                "table_A_6": seeds,
                **{k: Table(k, [], []) for k in ("table_5_1", "table_5_2", "table_5_6")},
                **{k: Table(k, [], []) for k in ("table_A_4", "table_A_5", "table_A_7")},
                **{k: Table(k, [], []) for k in ("table_5_3", "table_5_4")},
            }
        )
    )
    assert index[("table_5_5", "Mean", "Pairnet")].verdict == "within_rounding"
    assert index[("table_5_5", "Span", "Pairnet")].verdict == "within_rounding"
    assert index[("table_5_5", "Mean+Span (joint)", "Pairnet")].verdict == "inconsistent"


# ------------------------------------------------------------------ builders vs thesis


def test_builders_reproduce_printed_summaries(paper: dict[str, Table]) -> None:
    """Feeding the printed per-seed / per-agent rows to the builders gives the printed
    summary rows (to the printed digits, or within rounding where the audit says so)."""
    index = _audit_index(audit_thesis(paper))
    keys = {"Pair": "pair", "Triplet": "triplet", "Naive Triplet": "naive_triplet"}
    nets = {"Pairnet": "pair", "Tripletnet": "triplet", "NaiveTripletnet": "naive_triplet"}

    def per_seed(name: str, columns: dict[str, str]) -> dict[str, dict[int, float]]:
        t = paper[name]
        return {k: {int(r): t.get(r, c) for r in t.row_labels} for c, k in columns.items()}

    a4, a5 = paper["table_A_4"], paper["table_A_5"]
    n_train, n_test = (
        int(a4.get("0", "Number of trajectories")),
        int(a5.get("0", "Number of trajectories")),
    )
    ref = {
        col.lower(): {n_train: a4.get("0", col), n_test: a5.get("0", col)}
        for col in ("Best", "Worst", "Random")
    }
    built = dict(
        zip(
            ("table_5_1", "table_5_2", "table_A_4", "table_A_5"),
            build_ndcg_tables(
                per_seed("table_A_4", keys), per_seed("table_A_5", keys), n_train, n_test, **ref
            ),
            strict=True,
        )
    )
    built |= dict(
        zip(
            ("table_5_5", "table_5_6", "table_A_6", "table_A_7"),
            build_correlation_tables(
                per_seed("table_A_6", nets), per_seed("table_A_7", nets), n_train
            ),
            strict=True,
        )
    )
    p3, p4 = paper["table_5_3"], paper["table_5_4"]
    per_agent = {k: [(p4.get(r, c), p3.get(r, c)) for r in AGENT_ROWS] for c, k in nets.items()}
    built["table_5_3"], built["table_5_4"] = build_policy_tables(
        per_agent,
        p4.get("Mean", "tau"),
        p4.get("Max", "tau"),
        p3.get("Mean", "tau"),
        p3.get("Max", "tau"),
    )
    for name, table in built.items():
        printed = paper[name]
        assert table.columns == printed.columns and table.row_labels == printed.row_labels
        for label, cells in printed.rows:
            for column, value in zip(printed.columns, cells, strict=True):
                got = table.get(label, column)
                if value is None:
                    assert got is None, (name, label, column)
                    continue
                assert got is not None, (name, label, column)
                decimals = printed.decimals(label, column)
                audit = index.get((name, label, column))
                if audit is not None and audit.verdict == "within_rounding":
                    assert abs(got - value) <= audit.bound + 1e-12
                else:
                    assert round(got, decimals) == pytest.approx(value), (name, label, column)


# ------------------------------------------------------------------ tolerances, claims


def test_tolerances_cover_every_table(paper: dict[str, Table]) -> None:
    tol = load_tolerances(PAPER / "tolerances.yaml", paper)
    assert set(tol.tables) == set(TABLE_SPECS)
    kinds = {
        t.kind
        for entry in tol.tables.values()
        for t in [entry.default, *(r.tolerance for r in entry.rules)]
    }
    assert {"exact", "absolute", "relative", "statistical", "ratio", "report_only"} <= kinds
    for name, entry in tol.tables.items():
        # The analytic columns are exact, the Random column statistical, wherever they exist.
        for column, kind in (
            ("Best", "exact"),
            ("Worst", "exact"),
            ("Number of trajectories", "exact"),
            ("Random", "statistical"),
        ):
            if column in TABLE_SPECS[name].columns:
                for row in TABLE_SPECS[name].rows:
                    assert entry.for_cell(row, column).kind == kind, (name, row, column)


def test_tolerance_derivations(paper: dict[str, Table]) -> None:
    """The numbers written into tolerances.yaml follow from their stated formulas."""
    raw = yaml.safe_load((PAPER / "tolerances.yaml").read_text())
    t = stats.t.ppf(0.995, 4)
    f = stats.f.ppf(0.995, 4, 4)
    to_sample = math.sqrt(5 / 4)  # printed Std is ddof=0 over 5 agents
    expected_mean = t * to_sample * math.sqrt(2 / 5)
    expected_max = t * to_sample * math.sqrt(2)
    for name in ("table_5_3", "table_5_4"):
        rules = raw["tables"][name]["rules"]
        by_row = {tuple(r.get("rows", [])): r for r in rules}
        assert by_row[("Mean",)]["atol_from"]["multiplier"] == pytest.approx(
            expected_mean, abs=5e-5
        )
        assert by_row[("Max",)]["atol_from"]["multiplier"] == pytest.approx(expected_max, abs=5e-5)
        std_rule = by_row[("Std",)]
        assert std_rule["max_ratio"] == pytest.approx(math.sqrt(f), abs=5e-5)
        assert std_rule["min_ratio"] == pytest.approx(1 / math.sqrt(f), abs=5e-5)
        # Demonstrations: t * sqrt(2) * largest coefficient of variation of the agents.
        table = paper[name]
        cv = max(
            table.get("Std", c) * to_sample / table.get("Mean", c)
            for c in ("Pairnet", "NaiveTripletnet", "Tripletnet")
        )
        demo = next(r for r in rules if r.get("columns") == ["tau"])
        assert demo["rtol"] == pytest.approx(t * math.sqrt(2) * cv, abs=5e-5)


def test_claims_hold_on_the_printed_numbers(paper: dict[str, Table]) -> None:
    """Checks the encoding of every claim: the thesis' own numbers must satisfy it."""
    claims = load_claims(PAPER / "claims.yaml")
    ids = {c.id for c in claims.claims}
    assert {
        "extrapolation_only_triplet_above_random",
        "extrapolation_triplet_highest",
        "pair_naive_farther_than_demonstrations",
        "triplet_most_power_efficient",
        "triplet_highest_correlation",
    } <= ids
    for claim in claims.claims:
        assert claim.section.split(".")[0] in {"5", "6"}, claim.id
    results = check_claims(claims, paper, paper, RandomNdcg())
    assert [r.id for r in results if r.verdict != "pass"] == []


def test_paper_dir_missing_file_is_input_error(tmp_path: Path) -> None:
    shutil.copytree(PAPER, tmp_path / "p")
    (tmp_path / "p" / "table_A_7.csv").unlink()
    with pytest.raises(InputError, match=r"table_A_7\.csv: file is missing"):
        load_table_dir(tmp_path / "p", "paper tables")
    with pytest.raises(TableFileError):
        read_table_csv(tmp_path / "p" / "table_A_7.csv")
