"""The README's generated sentences (``repro readme-results``): written from the pages,
checked against them, never typed."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.report.readme import (
    begin_marker,
    comparison_verdict,
    end_marker,
    swimmer_sentence,
)

runner = CliRunner()

PAGE = (
    "# Agents beside the controls\n\n## Summary\n\nOf the thesis' 6 printed agent means, 1 are "
    "indistinguishable.\nSection 5's rule (distance >= 1 m) per approach: pair 1 of 5.\n\n"
    "## Controls\n"
)

COMPARISON = (
    "# Thesis tables vs regenerated tables\n\n## Provenance\n\n- stage: tables\n\n"
    "## Summary\n\nFAIL: cells 3 fail, 1 missing, 5 pass; claims 1 fail, 2 pass\n\nFailures:\n\n"
    "- FAIL table_5_1 / Mean / Pair: printed 0.9980, regenerated 0.9955\n"
    "- MISSING table_5_4 / Mean / Tripletnet: printed 1.2144, regenerated nan\n"
    "- FAIL table_5_1 / Std / Pair: printed 0.0010, regenerated 0.0100\n"
    "- FAIL table_5_3 / Max / Pairnet: printed 559.37, regenerated 809.5\n"
    "- FAIL claim triplet_least_distance (5.2): Triplet is not the least\n\n"
    "## Cells\n\n- FAIL table_9 / x / y: not a failure line of the summary\n"
)
STANDING = (
    "On all nets and agents (`repro/comparison_unfiltered.md`): FAIL: cells 3 fail, 1 missing, "
    "5 pass; claims 1 fail, 2 pass; cells not passing per table: table_5_1 2, table_5_4 1, "
    "table_5_3 1; claims not passing: triplet_least_distance. Under section 5's 1 m filter "
    "(`repro/comparison.md`): PASS: cells 5 pass; claims 2 pass; cells not passing per table: "
    "none; claims not passing: none."
)


def _readme(tmp_path: Path, block: str, standing: str = "") -> Path:
    path = tmp_path / "README.md"
    path.write_text(
        "# x\n\nbefore\n\n"
        + begin_marker("selection")
        + "\n"
        + block
        + end_marker("selection")
        + "\n\nbetween\n\n"
        + begin_marker("standing")
        + "\n"
        + standing
        + end_marker("standing")
        + "\n\n"
        + begin_marker("swimmer")
        + "\n"
        + end_marker("swimmer")
        + "\n\nafter\n"
    )
    return path


def _arm(setting: str, approach: str, above: int, n: int, iqm: float) -> dict:
    interval = {"point": iqm, "low": iqm - 0.1, "high": iqm + 0.1}
    return {
        "setting": setting,
        "approach": approach,
        "agents": list(range(n)),
        "above_best_demonstration": {"mean_action": above, "sampled": above},
        "iqm": {"mean_action": interval, "sampled": interval},
    }


def _verdict(above: int, n: int) -> dict:
    return {"passed": above >= 3, "n_above_best_demo": above, "n_agents": n, "min_above": 3}


CALIBRATION = {
    "demonstrations": {"train_best": 80.0},
    "controls": {"ground_truth": {"true_return_mean_action": 160.0}},
    "question": {
        "arms": [_arm("trex", "trex_pair", 1, 5, 0.25), _arm("thesis", "pair", 0, 3, -0.1)]
    },
    "verdicts": {"trex": _verdict(1, 5), "thesis": _verdict(0, 3)},
}
"""A calibration Swimmer summary: T-REX's recipe 1 of 5 above the best demonstration."""

STUDY_HEADER = (
    "rank,variant,status,{c},n_agents,iqm,iqm_low,iqm_high,gt_{c},gt_n_agents,yardstick_passes"
)


def _study(tmp_path: Path, name: str, count: str, rows: list[str], commit: str) -> Path:
    folder = tmp_path / name
    folder.mkdir(exist_ok=True)
    (folder / "study.csv").write_text("\n".join([STUDY_HEADER.format(c=count), *rows]) + "\n")
    done = [r.split(",")[1] for r in rows if ",done," in r]
    (folder / "experiments.json").write_text(json.dumps({v: {"baseline": commit} for v in done}))
    return folder


def _swimmer_pages(tmp_path: Path) -> list[str]:
    summary = tmp_path / "swimmer_summary.json"
    summary.write_text(json.dumps(CALIBRATION))
    swim = _study(
        tmp_path,
        "study4",
        "swimming",
        [
            "2,observation,done,2,3,0.20,0.10,0.30,3,3,True",
            "1,relabel,done,3,3,0.40,0.35,0.45,3,3,True",
            ",drex,not run,,,,,,,,",
        ],
        "f770bcee56",
    )
    walk = _study(
        tmp_path,
        "study5",
        "walking",
        [
            "1,relabel,done,2,3,0.10,0.00,0.20,3,3,True",
            "2,observation,done,0,3,0.00,-0.05,0.05,3,3,True",
        ],
        "5513138abc",
    )
    return [
        "--swimmer-summary",
        str(summary),
        "--swimmer-study",
        str(swim),
        "--snake-study",
        str(walk),
    ]


SWIMMER = (
    "T-REX's headline test on Swimmer-v5 (at least 3 of 5 agents above the best training "
    "demonstration) fails with 1 of 5: the snake's failure is shared by the snake-like "
    "standard task. Swimmer-v5 in the calibration (`calibration/results/swimmer/summary.json`, "
    "mean action): agents above the best training demonstration (true return 80.00; the "
    "ground-truth control 160.00, 2.00 x it) per arm, T-REX's recipe: trex_pair 1 of 5 (IQM "
    "0.25 [0.15, 0.35]); the thesis' set-up: pair 0 of 3 (IQM -0.10 [-0.20, 0.00]). Study 4 "
    "on Swimmer (`studies/swimmer/results/study.csv`): relabel 3 of 3 swim (IQM 0.40 [0.35, "
    "0.45]); observation 2 of 3 swim (IQM 0.20 [0.10, 0.30]) (yardstick 3 of 3 ground-truth "
    "agents swim, it passes; ran at commit f770bce); without a result: drex. Study 5 on the snake "
    "(`studies/swimmer_on_snake/results/study.csv`): relabel 2 of 3 walk (IQM 0.10 [0.00, "
    "0.20]); observation 0 of 3 walk (IQM 0.00 [-0.05, 0.05]) (yardstick 3 of 3 ground-truth "
    "agents walk, it passes; ran at commit 5513138). Carrying swimming (a majority of the agents): "
    "observation, relabel; carrying the snake's locomotion as well: relabel."
)


def _comparisons(tmp_path: Path) -> tuple[Path, Path]:
    unfiltered, filtered = tmp_path / "comparison_unfiltered.md", tmp_path / "comparison.md"
    unfiltered.write_text(COMPARISON)
    filtered.write_text(
        "# Thesis tables vs regenerated tables\n\n## Summary\n\nPASS: cells 5 pass; claims 2 pass\n"
    )
    return unfiltered, filtered


def _run(readme: Path, controls: Path, *extra: str):  # type: ignore[no-untyped-def]
    options: list[str] = []
    if "--comparison" not in extra:  # the test's own pages, beside its README
        unfiltered, filtered = _comparisons(readme.parent)
        options = ["--comparison-unfiltered", str(unfiltered), "--comparison", str(filtered)]
    if "--swimmer-summary" not in extra:
        options += _swimmer_pages(readme.parent)
    return runner.invoke(
        app,
        ["readme-results", "--readme", str(readme), "--controls", str(controls), *options, *extra],
    )


def test_the_committed_readme_states_the_committed_pages() -> None:
    repro = ROOT / "repro"
    result = _run(
        ROOT / "README.md",
        repro / "controls.md",
        "--comparison",
        str(repro / "comparison.md"),
        "--comparison-unfiltered",
        str(repro / "comparison_unfiltered.md"),
        "--swimmer-summary",
        str(ROOT / "calibration" / "results" / "swimmer" / "summary.json"),
        "--swimmer-study",
        str(ROOT / "studies" / "swimmer" / "results"),
        "--snake-study",
        str(ROOT / "studies" / "swimmer_on_snake" / "results"),
        "--check",
    )
    assert result.exit_code == 0, result.output


def test_a_comparison_page_gives_its_summary_and_what_did_not_pass() -> None:
    summary, per_table, claims = comparison_verdict(COMPARISON)
    assert summary == "FAIL: cells 3 fail, 1 missing, 5 pass; claims 1 fail, 2 pass"
    assert per_table == {"table_5_1": 2, "table_5_4": 1, "table_5_3": 1}  # the page's order
    assert claims == ["triplet_least_distance"]


def test_the_block_is_written_from_the_page_and_checked(tmp_path: Path) -> None:
    controls = tmp_path / "controls.md"
    controls.write_text(PAGE)
    readme = _readme(tmp_path, "an old sentence\nover two lines\n")
    assert _run(readme, controls, "--check").exit_code == 1  # stale: named, nothing written
    assert "an old sentence" in readme.read_text()
    assert _run(readme, controls).exit_code == 0
    text = readme.read_text()
    assert text == (
        f"# x\n\nbefore\n\n{begin_marker('selection')}\n"
        "Section 5's rule (distance >= 1 m) per approach: pair 1 of 5.\n"
        f"{end_marker('selection')}\n\nbetween\n\n{begin_marker('standing')}\n"
        f"{STANDING}\n{end_marker('standing')}\n\n{begin_marker('swimmer')}\n"
        f"{SWIMMER}\n{end_marker('swimmer')}\n\nafter\n"
    )
    assert _run(readme, controls, "--check").exit_code == 0
    assert _run(readme, controls).exit_code == 0 and readme.read_text() == text  # idempotent


def test_bad_inputs_exit_2_naming_the_file(tmp_path: Path) -> None:
    controls = tmp_path / "controls.md"
    controls.write_text(PAGE.replace("Section 5's rule", "Another rule"))
    readme = _readme(tmp_path, "")
    result = _run(readme, controls)
    cli_one_line_exit_2(result, "controls.md: its summary has no line")
    controls.write_text(PAGE)
    readme.write_text("# no markers\n")
    result = _run(readme, controls)
    cli_one_line_exit_2(result, "README.md: needs one line")
    assert readme.read_text() == "# no markers\n"
    result = _run(readme, tmp_path / "none.md")
    cli_one_line_exit_2(result, "none.md")
    readme = _readme(tmp_path, "old\n", "old\n")
    before = readme.read_text()
    unfiltered, filtered = _comparisons(tmp_path)
    unfiltered.write_text(COMPARISON.replace("FAIL: cells", "cells"))
    result = _run(
        readme, controls, "--comparison", str(filtered), "--comparison-unfiltered", str(unfiltered)
    )
    cli_one_line_exit_2(result, "comparison_unfiltered.md: its summary has no line")
    assert readme.read_text() == before


def test_the_swimmer_sentence_says_which_variant_carries_both() -> None:
    swim = [
        {"rank": "1", "variant": "relabel", "status": "done", "swimming": "3", "n_agents": "3",
         "gt_swimming": "3", "gt_n_agents": "3", "yardstick_passes": "True"},
        {"rank": "2", "variant": "observation", "status": "done", "swimming": "1",
         "n_agents": "3", "gt_swimming": "3", "gt_n_agents": "3", "yardstick_passes": "True"},
    ]  # fmt: skip
    walk = [
        {"rank": "1", "variant": "relabel", "status": "done", "walking": "3", "n_agents": "3",
         "gt_walking": "1", "gt_n_agents": "3", "yardstick_passes": "False"},
    ]  # fmt: skip
    text = swimmer_sentence(CALIBRATION, swim, ["abcdef123"], walk, [None])
    assert (
        "relabel 3 of 3 swim; observation 1 of 3 swim (yardstick 3 of 3 ground-truth agents "
        "swim, it passes" in text
    )  # no IQM
    assert text.endswith("Carrying swimming (a majority of the agents): relabel; carrying the "
                         "snake's locomotion as well: none.")  # fmt: skip
    assert (
        "1 of 3 ground-truth agents walk, it fails; ran at a commit its record does not name"
        in text
    )
    passing = dict(CALIBRATION, verdicts={"trex": _verdict(4, 5)})
    assert "passes with 4 of 5: the snake's failure is not shared" in swimmer_sentence(
        passing, swim, [], [], []
    )
    assert "on the snake (`studies/swimmer_on_snake/results/study.csv`): no declared variant" in (
        swimmer_sentence(CALIBRATION, swim, [], [], [])
    )


def test_a_missing_or_bad_study_table_exits_2_naming_it(tmp_path: Path) -> None:
    controls = tmp_path / "controls.md"
    controls.write_text(PAGE)
    readme = _readme(tmp_path, "old\n", "old\n")
    before = readme.read_text()
    pages = _swimmer_pages(tmp_path)
    (tmp_path / "study5" / "study.csv").unlink()
    result = _run(readme, controls, *pages)
    cli_one_line_exit_2(result, "study5/study.csv: not readable")
    assert readme.read_text() == before
    (tmp_path / "study5" / "study.csv").write_text("a,b\n1,2\n")
    result = _run(readme, controls, *pages)
    cli_one_line_exit_2(result, "study5/study.csv: not a study table")
    assert readme.read_text() == before
    (tmp_path / "study5" / "study.csv").write_bytes(b"\xff\xfe\x00rank")
    result = _run(readme, controls, *pages)
    cli_one_line_exit_2(result, "study5/study.csv: not a study table")
    assert readme.read_text() == before
    pages = _swimmer_pages(tmp_path)
    (tmp_path / "swimmer_summary.json").write_text(json.dumps({"verdicts": {}}))
    result = _run(readme, controls, *pages)
    cli_one_line_exit_2(result, "swimmer_summary.json")
    assert readme.read_text() == before
