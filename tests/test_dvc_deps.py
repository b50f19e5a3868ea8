"""dvc.yaml's deps cover every source file a stage's command can reach (issue 10).

A result that ``dvc repro`` calls up to date although the code that made it changed is
the worst bug a reproducibility artifact can have; this test makes it impossible.
"""

from __future__ import annotations

import pytest
import yaml

from conftest import ROOT
from snake_trex.cli import app
from snake_trex.pipeline.deps import required_files, stage_commands, uncovered

STAGES = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]
CALIBRATION = ROOT / "calibration"  # the calibration pipeline, its paths relative to it
CALIBRATION_STAGES = yaml.safe_load((CALIBRATION / "dvc.yaml").read_text())["stages"]
STUDY = ROOT / "studies" / "paper_scale"  # study 2 (issue 20), its paths relative to it
STUDY_STAGES = yaml.safe_load((STUDY / "dvc.yaml").read_text())["stages"]
REMEDIES = ROOT / "studies" / "remedies"  # study 3 (issue 20)
REMEDIES_STAGES = yaml.safe_load((REMEDIES / "dvc.yaml").read_text())["stages"]
SWITCHES = ROOT / "studies" / "calibration_switches"  # the calibration's switch study
SWIMMER = ROOT / "studies" / "swimmer"  # study 4 (issue 28): T-REX's recipe on Swimmer-v5
SWIMMER_STAGES = yaml.safe_load((SWIMMER / "dvc.yaml").read_text())["stages"]
ON_SNAKE = ROOT / "studies" / "swimmer_on_snake"  # study 5 (issue 28): study 4's on the snake
ON_SNAKE_STAGES = yaml.safe_load((ON_SNAKE / "dvc.yaml").read_text())["stages"]
SWITCHES_STAGES = yaml.safe_load((SWITCHES / "dvc.yaml").read_text())["stages"]
CROSS_TASK = ROOT / "cross_task"  # issue 28, item 5: reads the calibration's and the snake's
CROSS_TASK_STAGES = yaml.safe_load((CROSS_TASK / "dvc.yaml").read_text())["stages"]
COMMANDS = {c.name: c.callback for c in app.registered_commands}
ALL_STAGES = (
    [(ROOT, name, spec) for name, spec in STAGES.items()]
    + [(CALIBRATION, name, spec) for name, spec in CALIBRATION_STAGES.items()]
    + [(STUDY, name, spec) for name, spec in STUDY_STAGES.items()]
    + [(REMEDIES, name, spec) for name, spec in REMEDIES_STAGES.items()]
    + [(SWITCHES, name, spec) for name, spec in SWITCHES_STAGES.items()]
    + [(SWIMMER, name, spec) for name, spec in SWIMMER_STAGES.items()]
    + [(ON_SNAKE, name, spec) for name, spec in ON_SNAKE_STAGES.items()]
    + [(CROSS_TASK, name, spec) for name, spec in CROSS_TASK_STAGES.items()]
)


@pytest.mark.parametrize(
    ("root", "stage", "spec"),
    ALL_STAGES,
    ids=[f"{root.name}:{stage}" for root, stage, _ in ALL_STAGES],
)
def test_stage_deps_cover_the_code_it_reaches(root, stage: str, spec: dict) -> None:  # type: ignore[no-untyped-def]
    for name in stage_commands(spec["cmd"]):
        files = required_files(COMMANDS[name])
        assert files, name
        missing = uncovered(files, spec.get("deps", []), root)
        assert not missing, f"stage {stage} ({name}) reaches files not in its deps: {missing}"


def test_an_incomplete_calibration_stage_is_caught() -> None:
    spec = CALIBRATION_STAGES["policy_trex_hopper"]
    deps = [d for d in spec["deps"] if d != "../src/snake_trex/rl/learned_reward.py"]
    missing = uncovered(required_files(COMMANDS["train-policy"]), deps, CALIBRATION)
    assert missing == ["../src/snake_trex/rl/learned_reward.py"]


def test_an_incomplete_cross_task_stage_is_caught() -> None:
    spec = CROSS_TASK_STAGES["ranking_vs_rl"]
    dep = "../src/snake_trex/report/ranking_vs_rl_files.py"
    deps = [d for d in spec["deps"] if d != dep]
    assert len(deps) == len(spec["deps"]) - 1
    assert uncovered(required_files(COMMANDS["ranking-vs-rl"]), deps, CROSS_TASK) == [dep]


def _without(stage: str, dep: str) -> list[str]:
    deps = list(STAGES[stage]["deps"])
    assert dep in deps
    return [d for d in deps if d != dep]


@pytest.mark.parametrize(
    ("stage", "dep", "expected"),
    [
        # omissions of the kind issue 10 found in the committed dvc.yaml
        ("ranking", "src/snake_trex/evaluation", "src/snake_trex/evaluation/metrics.py"),
        ("reward_net", "src/snake_trex/preference", "src/snake_trex/preference/trajectories.py"),
        ("policy", "src/snake_trex/rl", "src/snake_trex/rl/reward_wrapper.py"),
        # reached only through a helper function the command calls (_learned_reward)
        ("policy", "src/snake_trex/preference/prefnet.py", "src/snake_trex/preference/prefnet.py"),
        ("evaluate_policy", "src/snake_trex/rl", "src/snake_trex/rl/policy.py"),
        ("compare", "src/snake_trex/audit", "src/snake_trex/audit/compare.py"),
        ("tables", "src/snake_trex/commands/report.py", "src/snake_trex/commands/report.py"),
        ("demonstrate", "src/snake_trex/config.py", "src/snake_trex/config.py"),
    ],
)
def test_an_incomplete_stage_is_caught(stage: str, dep: str, expected: str) -> None:
    (name,) = set(stage_commands(STAGES[stage]["cmd"]))
    missing = uncovered(required_files(COMMANDS[name]), _without(stage, dep), ROOT)
    assert expected in missing


def test_lazy_imports_inside_the_command_count() -> None:
    # evaluate-ranking imports the metrics only inside its function body
    files = {str(f.relative_to(ROOT)) for f in required_files(COMMANDS["evaluate-ranking"])}
    assert "src/snake_trex/evaluation/metrics.py" in files
    # ... and another command's lazy imports do not: make-tables never trains a net
    files = {str(f.relative_to(ROOT)) for f in required_files(COMMANDS["make-tables"])}
    assert "src/snake_trex/preference/training.py" not in files
    assert "src/snake_trex/commands/rl.py" not in files


def _reached(command: str) -> set[str]:
    return {str(f.relative_to(ROOT)) for f in required_files(COMMANDS[command])}


def test_registering_the_commands_reaches_no_steps_code() -> None:
    # The CLI imports every command module, so their top-level imports are in every
    # stage's deps: only the shared helpers may be there, not config.py, the trajectory
    # file or provenance (docs/pipeline.md, "What a stage depends on").
    import ast

    from snake_trex.pipeline.deps import reached_modules

    reached = reached_modules([(ast.parse("import snake_trex.cli"), "snake_trex")])
    commands = {m for m in reached if m.startswith("snake_trex.commands.")}
    assert {m.rsplit(".", 1)[1] for m in commands if m.rsplit(".", 1)[1].startswith("_")} == {
        "_common"
    }
    assert reached - commands == {
        "snake_trex",
        "snake_trex._kernels",  # the package's import pins the kernels (issue 29)
        "snake_trex.cli",
        "snake_trex.commands",
        "snake_trex.io",
    }


def test_a_stage_depends_on_the_helpers_it_calls() -> None:
    # calibration-report reads --params, calibration-page (same module) does not
    page, report = _reached("calibration-page"), _reached("calibration-report")
    for f in ("src/snake_trex/config.py", "src/snake_trex/commands/_params.py"):
        assert f in report and f not in page
    assert "src/snake_trex/report/calibration_page.py" in page
    assert "src/snake_trex/report/calibration_summary.py" not in page
    # evaluate-ranking reads demonstrations and writes metrics; make-tables does neither
    ranking, tables = _reached("evaluate-ranking"), _reached("make-tables")
    for f in ("preference/trajectories.py", "commands/_demonstrations.py", "commands/_metrics.py"):
        assert f"src/snake_trex/{f}" in ranking and f"src/snake_trex/{f}" not in tables


def test_every_output_lies_under_the_outputs_provenance_ignores() -> None:
    # provenance.git_commit does not call HEAD dirty for changes under PIPELINE_OUTPUTS;
    # an output elsewhere would make every later stage's record "-dirty" in a run.
    from snake_trex.pipeline.provenance import PIPELINE_OUTPUTS

    # Studies 2 to 5 are not in the list: they run as DVC experiments, whose workspace
    # differs from HEAD by design (a variant's -S params), so their records say "-dirty" and the
    # experiment's params (dvc exp show) say what differs.
    for root, name, stage in ALL_STAGES:
        if root in (STUDY, REMEDIES, SWIMMER, ON_SNAKE):
            continue
        spec = stage.get("do", stage)
        for kind in ("outs", "metrics", "plots"):
            for out in spec.get(kind, []):
                path = out if isinstance(out, str) else next(iter(out))
                parts = str((root / path).relative_to(ROOT)).split("/")
                prefixes = {"/".join(parts[: i + 1]) for i in range(len(parts))}
                assert prefixes & set(PIPELINE_OUTPUTS), (name, path)


@pytest.mark.parametrize(
    "pipeline",
    [CALIBRATION, STUDY, REMEDIES, SWITCHES, SWIMMER, ON_SNAKE, CROSS_TASK],
    ids=["calibration", "study", "remedies", "switches", "swimmer", "on_snake", "cross_task"],
)
def test_generated_pipelines_are_what_their_generator_writes(pipeline, capsys) -> None:  # type: ignore[no-untyped-def]
    import runpy

    # in this process (the deps' imports are loaded already), as `generate.py --check`
    generator = runpy.run_path(str(pipeline / "generate.py"), run_name="generator")
    assert generator["main"](True) == 0, capsys.readouterr().out
