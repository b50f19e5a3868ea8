"""The listwise extension of the snake's ranking half (issue 27, item 6; docs/preference.md
"The listwise extension page"): its params, its bad inputs, its page's cells."""

from __future__ import annotations

import copy
import csv
import io
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import ConfigError, load_params, merge_overrides, parse_params, read_yaml
from snake_trex.io import FileProblem
from snake_trex.report.builders import build_correlation_tables, build_ndcg_tables
from snake_trex.report.listwise import (
    METRIC_KEYS,
    cells_csv,
    check_same_demonstrations,
    page_cells,
    parse_ranking,
    render_page,
)
from snake_trex.report.tables import N_COLUMN, NDCG_COLUMN_NAMES, NET_COLUMN_NAMES

runner = CliRunner()
APPROACHES = ("pair", "triplet", "naive_triplet")
SEEDS = (0, 1, 2)


def _params_data(overrides: dict | None = None) -> dict:
    return merge_overrides(read_yaml(ROOT / "params.yaml"), overrides or {})


def _params_file(tmp_path: Path, overrides: dict | None = None, drop: str | None = None) -> Path:
    data = _params_data(overrides)
    if drop is not None:
        del data[drop]
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


# --------------------------------------------------------------------------- params


def test_the_repository_params_declare_the_thesis_approaches_with_plackett_luce() -> None:
    p = load_params(ROOT / "params.yaml")
    ext = p.extension_listwise
    assert ext is not None and ext.loss == "plackett_luce"
    assert ext.approaches == p.reward_net.approaches == APPROACHES
    listwise = p.listwise()
    # the extension's nets: its loss and approaches, every other setting reward_net's
    assert listwise.reward_net.loss == "plackett_luce"
    assert listwise.reward_net.model_dump(exclude={"loss"}) == p.reward_net.model_dump(
        exclude={"loss"}
    )
    assert listwise.data == p.data and listwise.evaluation == p.evaluation
    assert p.reward_net.loss == "thesis_bce"  # the original is left alone


@pytest.mark.parametrize(
    ("section", "key"),
    [
        ({"loss": "plackett_luce", "approaches": []}, "extension_listwise.approaches"),
        (
            {"loss": "plackett_luce", "approaches": ["pair", "pair"]},
            "extension_listwise.approaches",
        ),
        ({"loss": 3, "approaches": ["pair"]}, "extension_listwise.loss"),
        ({"approaches": ["pair"]}, "extension_listwise.loss"),
        (
            {"loss": "plackett_luce", "approaches": ["pair"], "seeds": [0]},
            "extension_listwise.seeds",
        ),
    ],
)
def test_a_bad_section_names_its_key(section: dict, key: str) -> None:
    data = _params_data()
    data["extension_listwise"] = section
    with pytest.raises(ConfigError) as err:
        parse_params(data, "params.yaml")
    assert f"params.yaml: {key}:" in str(err.value)


def test_the_extensions_relation_to_reward_net_is_checked_where_it_runs() -> None:
    # a study's params carry the section with other approaches (studies/): valid...
    study = parse_params(_params_data({"reward_net": {"approaches": ["pair"]}}))
    # ... but the extension's stages refuse them, naming the key
    with pytest.raises(ValueError, match=r"^extension_listwise.approaches: \['triplet', 'naive"):
        study.listwise()
    same = parse_params(_params_data({"extension_listwise": {"loss": "thesis_bce"}}))
    with pytest.raises(ValueError, match=r"^extension_listwise.loss: 'thesis_bce' is reward_net"):
        same.listwise()
    data = _params_data()
    del data["extension_listwise"]
    with pytest.raises(ValueError, match=r"^extension_listwise: the section is missing"):
        parse_params(data).listwise()


def test_the_listwise_nets_fit_the_thesis_nets_tuples() -> None:
    """Net (approach, seed) of either loss is trained on the same tuples: the dataset is
    a function of the seed and the data settings, not of the loss."""
    from snake_trex.preference.noise_ranking import net_tuples
    from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

    p = parse_params(_params_data({"data": {"n_sub": 8, "sub_len": 10}}))
    train = make_trajectories(
        SyntheticConfig(n_trajectories=6, length=40), rng=np.random.default_rng(0)
    )
    for approach in APPROACHES:
        thesis, _ = net_tuples(p, approach, 1, train=train)
        listwise, _ = net_tuples(p.listwise(), approach, 1, train=train)
        np.testing.assert_array_equal(thesis.members, listwise.members)
        np.testing.assert_array_equal(thesis.labels, listwise.labels)
        np.testing.assert_array_equal(thesis.states, listwise.states)


# --------------------------------------------------------------------------- bad input


def _one_line(args: list[str], expected: str) -> None:
    cli_one_line_exit_2(runner.invoke(app, args), expected)


def _listwise_stages(path: Path, tmp_path: Path, approach: str = "triplet") -> list[list[str]]:
    return [
        [
            *("train-reward", "--listwise", "--params", str(path), "--approach", approach),
            *(
                "--seed",
                "0",
                "--out",
                str(tmp_path / "n.pt"),
                "--metrics",
                str(tmp_path / "m.json"),
            ),
        ],
        [
            "evaluate-ranking",
            "--listwise",
            "--params",
            str(path),
            "--out",
            str(tmp_path / "r.json"),
        ],
    ]


def test_a_loss_that_does_not_fit_the_extensions_approaches_is_refused_by_name(
    tmp_path: Path, indifferent_approach
) -> None:  # type: ignore[no-untyped-def]
    def refused(overrides: dict, expected: str) -> None:
        path = _params_file(tmp_path, overrides)
        # every stage that checks the registries' names checks the section's, with or
        # without --listwise (repro params, the thesis' train-reward too)
        for args in [
            ["params", "--base", str(path)],
            *_listwise_stages(path, tmp_path),
            [
                *("train-reward", "--params", str(path), "--approach", "pair", "--seed", "0"),
                *("--out", str(tmp_path / "n.pt"), "--metrics", str(tmp_path / "m.json")),
            ],
        ]:
            _one_line(args, expected)
        assert not any(tmp_path.glob("[nmr].*"))  # nothing written

    # Bradley-Terry on the thesis' triplets
    refused(
        {"extension_listwise": {"loss": "bradley_terry"}},
        "extension_listwise.loss: 'bradley_terry' takes tuples of [2] members only; "
        "extension_listwise.approaches has 'triplet'",
    )
    # Plackett-Luce with labels that give no order
    refused(
        {
            "reward_net": {"approaches": ["pair", indifferent_approach.name]},
            "extension_listwise": {"approaches": [indifferent_approach.name]},
        },
        "extension_listwise.loss: 'plackett_luce' needs labels that order",
    )
    # an approach no registry knows, a loss no registry knows
    refused(
        {"extension_listwise": {"approaches": ["pair", "quadruplet"]}},
        "extension_listwise.approaches: unknown approach(es) ['quadruplet']",
    )
    refused({"extension_listwise": {"loss": "listnet"}}, "extension_listwise.loss: unknown loss")


def test_the_extensions_stages_refuse_what_they_cannot_run(tmp_path: Path) -> None:
    # no section
    path = _params_file(tmp_path, drop="extension_listwise")
    for args in _listwise_stages(path, tmp_path):
        _one_line(args, "extension_listwise: the section is missing")
    # an approach the thesis' nets do not have (nothing to set it beside)
    path = _params_file(tmp_path, {"reward_net": {"approaches": ["pair", "triplet"]}})
    for args in _listwise_stages(path, tmp_path):
        _one_line(args, "extension_listwise.approaches: ['naive_triplet'] not in reward_net")
    # the thesis' loss again
    path = _params_file(tmp_path, {"extension_listwise": {"loss": "thesis_bce"}})
    for args in _listwise_stages(path, tmp_path):
        _one_line(args, "extension_listwise.loss: 'thesis_bce' is reward_net.loss")
    # --approach not one of the extension's
    path = _params_file(tmp_path, {"extension_listwise": {"approaches": ["triplet"]}})
    _one_line(
        _listwise_stages(path, tmp_path, approach="pair")[0],
        "--approach: 'pair' is not in extension_listwise.approaches (triplet)",
    )
    assert not any(tmp_path.glob("[nmr].*"))


# --------------------------------------------------------------------------- the page


def _ranking(loss: str, rng: np.random.Generator, n_train: int = 6, n_test: int = 3) -> dict:
    """What evaluate-ranking writes, with random metrics."""

    def reference(n: int) -> dict:
        return {
            "n": n,
            "best": 1.0,
            "worst": 0.7 + n / 1000,
            "random_mean": 0.85,
            "random_std": 0.1,
        }

    nets = {
        a: {str(s): {k: float(rng.uniform(0.5, 1.0)) for k in METRIC_KEYS} for s in SEEDS}
        for a in APPROACHES
    }
    return {
        "loss": loss,
        "reference": {"train": reference(n_train), "test": reference(n_test)},
        "timesteps": list(range(n_train + n_test)),
        "ground_truth_returns": [float(i) for i in range(n_train + n_test)],
        "nets": nets,
        "provenance": {"git_commit": "abc1234", "created_utc": "2026-12-21T00:00:00+00:00"},
    }


def _parse(data: dict, name: str, loss: str):  # type: ignore[no-untyped-def]
    return parse_ranking(data, Path(name), loss, APPROACHES, SEEDS)


def test_the_thesis_loss_cells_are_the_thesis_tables_cells() -> None:
    rng = np.random.default_rng(0)
    thesis_data, listwise_data = _ranking("thesis_bce", rng), _ranking("plackett_luce", rng)
    thesis = _parse(thesis_data, "thesis.json", "thesis_bce")
    listwise = _parse(listwise_data, "listwise.json", "plackett_luce")
    cells = page_cells(thesis, listwise, APPROACHES, SEEDS)
    value = {(c.metric, c.approach, c.loss, c.row): c.value for c in cells}

    def per_seed(data: dict, key: str) -> dict:
        return {a: {int(s): v[key] for s, v in nets.items()} for a, nets in data["nets"].items()}

    ref = thesis_data["reference"]
    for loss, data in (("thesis_bce", thesis_data), ("plackett_luce", listwise_data)):
        t51, t52, a4, a5 = build_ndcg_tables(
            per_seed(data, "ndcg_train"),
            per_seed(data, "ndcg_test"),
            6,
            3,
            best={6: 1.0, 3: 1.0},
            worst={6: ref["train"]["worst"], 3: ref["test"]["worst"]},
            random={6: 0.85, 3: 0.85},
        )
        t55, t56, a6, a7 = build_correlation_tables(
            per_seed(data, "pearson_train"), per_seed(data, "spearman_train"), 6
        )
        for metric, summary, seeds, names in (
            ("ndcg_train", t51, a4, NDCG_COLUMN_NAMES),
            ("ndcg_test", t52, a5, NDCG_COLUMN_NAMES),
            ("pearson_train", t55, a6, NET_COLUMN_NAMES),
            ("spearman_train", t56, a7, NET_COLUMN_NAMES),
        ):
            for approach, column in names.items():
                for row in ("Mean", "Span"):
                    assert value[(metric, approach, loss, row)] == summary.get(row, column)
                for s in SEEDS:
                    assert value[(metric, approach, loss, str(s))] == seeds.get(str(s), column)
    # Kendall's τ: the same Mean and Span over the same seeds
    taus = [thesis_data["nets"]["triplet"][str(s)]["kendall_train"] for s in SEEDS]
    assert value[("kendall_train", "triplet", "thesis_bce", "Mean")] == pytest.approx(np.mean(taus))
    assert value[("kendall_train", "triplet", "thesis_bce", "Span")] == max(taus) - min(taus)
    # the CSV holds every cell once, at full precision
    rows = list(csv.DictReader(io.StringIO(cells_csv(cells))))
    assert len(rows) == len(METRIC_KEYS) * len(APPROACHES) * 2 * (len(SEEDS) + 2)
    assert {r["n"] for r in rows if r["metric"] == "ndcg_test"} == {"3"}
    first = rows[0]
    assert (
        float(first["value"])
        == value[(first["metric"], first["approach"], first["loss"], first["row"])]
    )


def test_the_page_sets_each_table_beside_its_thesis_table() -> None:
    rng = np.random.default_rng(1)
    thesis = _parse(_ranking("thesis_bce", rng), "thesis.json", "thesis_bce")
    listwise = _parse(_ranking("plackett_luce", rng), "listwise.json", "plackett_luce")
    cells = page_cells(thesis, listwise, APPROACHES, SEEDS)
    page = render_page(thesis, listwise, cells, "listwise.csv")
    for name in ("table_5_1", "table_5_2", "table_5_5", "table_5_6"):
        assert page.count(f"(beside {name})") == 1
    assert "Kendall's τ_b" in page and "abc1234" in page and "listwise.csv" in page
    section = page.split("(beside table_5_2)")[1].split("##")[0]
    header = next(line for line in section.splitlines() if line.startswith("| Row"))
    assert (
        header == f"| Row | {N_COLUMN} | Best | Worst | Random | Pair | Triplet | Naive Triplet |"
    )
    value = {(c.metric, c.approach, c.loss, c.row): c.value for c in cells}
    diff = (
        value[("ndcg_test", "triplet", "plackett_luce", "Mean")]
        - value[("ndcg_test", "triplet", "thesis_bce", "Mean")]
    )
    (line,) = [x for x in section.splitlines() if x.startswith("| Mean, `plackett_luce` - ")]
    assert line.split(" | ")[-2] == f"{diff:.4f}"
    correlation = page.split("(beside table_5_5)")[1].split("##")[0]
    assert (
        "| Row | Number of trajectories | Pairnet | Tripletnet | NaiveTripletnet |" in correlation
    )


def test_an_undefined_correlation_makes_its_summary_undefined() -> None:
    rng = np.random.default_rng(2)
    data = _ranking("plackett_luce", rng)
    data["nets"]["pair"]["1"]["pearson_train"] = math.nan  # a net predicting one constant
    thesis = _parse(_ranking("thesis_bce", rng), "thesis.json", "thesis_bce")
    listwise = _parse(data, "listwise.json", "plackett_luce")
    cells = page_cells(thesis, listwise, APPROACHES, SEEDS)
    value = {(c.metric, c.approach, c.loss, c.row): c.value for c in cells}
    assert math.isnan(value[("pearson_train", "pair", "plackett_luce", "Mean")])
    assert math.isnan(value[("pearson_train", "pair", "plackett_luce", "Span")])
    assert not math.isnan(value[("pearson_train", "triplet", "plackett_luce", "Mean")])
    assert "nan" in render_page(thesis, listwise, cells, "x.csv")
    # NDCG is defined for every ranking: a NaN there is a broken file
    data["nets"]["pair"]["1"]["ndcg_train"] = math.nan
    with pytest.raises(FileProblem, match=r"nets.pair.1.ndcg_train: expected a finite number"):
        _parse(data, "listwise.json", "plackett_luce")


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (lambda d: d.update(loss="thesis_bce"), "loss: 'thesis_bce', but the params' loss here"),
        (lambda d: d["nets"]["triplet"].pop("2"), "nets.triplet.2: expected an object"),
        (lambda d: d["nets"].pop("naive_triplet"), "nets.naive_triplet: expected an object"),
        (lambda d: d["nets"]["pair"]["0"].pop("kendall_train"), "nets.pair.0.kendall_train"),
        (lambda d: d["nets"]["pair"]["0"].update(ndcg_test="0.9"), "nets.pair.0.ndcg_test"),
        (lambda d: d["reference"]["test"].pop("worst"), "reference.test.worst"),
        (lambda d: d.pop("provenance"), "provenance: expected an object"),
    ],
)
def test_a_malformed_ranking_file_is_refused_by_key(change, expected: str) -> None:  # type: ignore[no-untyped-def]
    data = _ranking("plackett_luce", np.random.default_rng(3))
    change(data)
    with pytest.raises(FileProblem, match="^listwise.json: " + expected.replace("(", r"\(")):
        _parse(data, "listwise.json", "plackett_luce")


def test_both_files_must_rank_the_same_demonstrations() -> None:
    rng = np.random.default_rng(4)
    thesis_data = _ranking("thesis_bce", rng)
    thesis = _parse(thesis_data, "thesis.json", "thesis_bce")
    other = copy.deepcopy(thesis_data) | {"loss": "plackett_luce"}
    check_same_demonstrations(thesis, _parse(other, "listwise.json", "plackett_luce"))
    other["ground_truth_returns"][0] = -1.0
    with pytest.raises(FileProblem, match=r"^listwise.json: ranks other demonstrations than"):
        check_same_demonstrations(thesis, _parse(other, "listwise.json", "plackett_luce"))
    other = copy.deepcopy(thesis_data) | {"loss": "plackett_luce"}
    other["reference"]["train"]["random_mean"] = 0.5
    with pytest.raises(FileProblem, match=r"^listwise.json: reference: differs from thesis.json"):
        check_same_demonstrations(thesis, _parse(other, "listwise.json", "plackett_luce"))


def test_listwise_page_command(tmp_path: Path) -> None:
    rng = np.random.default_rng(5)
    params = _params_file(tmp_path)
    thesis, listwise = tmp_path / "thesis.json", tmp_path / "listwise.json"
    thesis.write_text(json.dumps(_ranking("thesis_bce", rng)))
    listwise.write_text(json.dumps(_ranking("plackett_luce", rng)))
    out, table = tmp_path / "page" / "listwise.md", tmp_path / "page" / "listwise.csv"
    args = [
        *("listwise-page", "--params", str(params), "--thesis", str(thesis)),
        *("--listwise", str(listwise), "--out", str(out), "--csv", str(table)),
    ]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    assert "(beside table_5_6)" in out.read_text()
    assert len(table.read_text().splitlines()) == 1 + 5 * 3 * 2 * 5
    # swapped files, a missing file, no section: one line naming the problem, exit 2
    swapped = [*args[:4], str(listwise), "--listwise", str(thesis), *args[7:]]
    _one_line(swapped, f"{listwise}: loss: 'plackett_luce', but the params' loss here is")
    _one_line([*args[:6], str(tmp_path / "none.json"), *args[7:]], "none.json: file is missing")
    no_section = _params_file(tmp_path, drop="extension_listwise")
    _one_line([args[0], "--params", str(no_section), *args[3:]], "extension_listwise: the section")
