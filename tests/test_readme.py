"""The README's generated sentences (``repro readme-results``): written from the pages,
checked against them, never typed."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from conftest import ROOT
from snake_trex.cli import app
from snake_trex.report.readme import begin_marker, comparison_verdict, end_marker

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
        + "\n\nafter\n"
    )
    return path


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
        f"{STANDING}\n{end_marker('standing')}\n\nafter\n"
    )
    assert _run(readme, controls, "--check").exit_code == 0
    assert _run(readme, controls).exit_code == 0 and readme.read_text() == text  # idempotent


def test_bad_inputs_exit_2_naming_the_file(tmp_path: Path) -> None:
    controls = tmp_path / "controls.md"
    controls.write_text(PAGE.replace("Section 5's rule", "Another rule"))
    readme = _readme(tmp_path, "")
    result = _run(readme, controls)
    assert result.exit_code == 2 and "controls.md: its summary has no line" in result.output
    controls.write_text(PAGE)
    readme.write_text("# no markers\n")
    result = _run(readme, controls)
    assert result.exit_code == 2 and "README.md: needs one line" in result.output
    assert readme.read_text() == "# no markers\n"
    result = _run(readme, tmp_path / "none.md")
    assert result.exit_code == 2 and "none.md" in result.output
    assert len(result.output.strip().splitlines()) == 1 and "Traceback" not in result.output
    readme = _readme(tmp_path, "old\n", "old\n")
    before = readme.read_text()
    unfiltered, filtered = _comparisons(tmp_path)
    unfiltered.write_text(COMPARISON.replace("FAIL: cells", "cells"))
    result = _run(
        readme, controls, "--comparison", str(filtered), "--comparison-unfiltered", str(unfiltered)
    )
    assert result.exit_code == 2 and "comparison_unfiltered.md: its summary has no line" in (
        result.output
    )
    assert len(result.output.strip().splitlines()) == 1 and readme.read_text() == before
