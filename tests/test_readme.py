"""The README's generated sentences (``repro readme-results``): written from the pages,
checked against them, never typed."""

from __future__ import annotations

from pathlib import Path

from typer.testing import CliRunner

from conftest import ROOT
from snake_trex.cli import app
from snake_trex.report.readme import begin_marker, end_marker

runner = CliRunner()

PAGE = (
    "# Agents beside the controls\n\n## Summary\n\nOf the thesis' 6 printed agent means, 1 are "
    "indistinguishable.\nSection 5's rule (distance >= 1 m) per approach: pair 1 of 5.\n\n"
    "## Controls\n"
)


def _readme(tmp_path: Path, block: str) -> Path:
    path = tmp_path / "README.md"
    path.write_text(
        "# x\n\nbefore\n\n"
        + begin_marker("selection")
        + "\n"
        + block
        + end_marker("selection")
        + "\n\nafter\n"
    )
    return path


def _run(readme: Path, controls: Path, *extra: str):  # type: ignore[no-untyped-def]
    return runner.invoke(
        app, ["readme-results", "--readme", str(readme), "--controls", str(controls), *extra]
    )


def test_the_committed_readme_states_the_committed_controls_page() -> None:
    result = _run(ROOT / "README.md", ROOT / "repro" / "controls.md", "--check")
    assert result.exit_code == 0, result.output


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
        f"{end_marker('selection')}\n\nafter\n"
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
