"""Does ranking quality predict RL success? (issue 28, item 5): rows, correlations, the
table, the figure's bytes, the command and its stage's one-line errors."""

from __future__ import annotations

import json
import math
import shlex
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import merge_overrides, read_yaml
from snake_trex.report.ranking_vs_rl import (
    ALL_TASKS,
    ArmInputs,
    arm_row,
    correlations,
    rows,
)
from snake_trex.report.ranking_vs_rl_render import render_figure, render_markdown

runner = CliRunner()


def _arm(task: str, setting: str, approach: str, spearman, passing: int, agents: int = 5, **kw):  # type: ignore[no-untyped-def]
    return ArmInputs(
        task=task,
        setting=setting,
        approach=approach,
        spearman=tuple(spearman),
        ndcg=kw.get("ndcg", tuple(0.5 + s / 2 for s in spearman)),
        kendall=kw.get("kendall"),
        n_agents=agents,
        n_passing=passing,
        criterion=kw.get("criterion", "above_best_demo"),
    )


def test_a_row_is_the_mean_and_range_over_nets_and_the_fraction_passing() -> None:
    row = arm_row(_arm("hopper", "thesis", "pair", (0.2, -0.4, 0.5), 1, agents=3))
    assert row.n_nets == 3
    assert math.isclose(row.spearman.mean, 0.1) and (row.spearman.low, row.spearman.high) == (
        -0.4,
        0.5,
    )
    assert math.isclose(row.ndcg.mean, 0.55) and row.kendall is None
    assert math.isclose(row.fraction, 1 / 3)


@pytest.mark.parametrize(
    ("arm", "message"),
    [
        (_arm("t", "s", "a", (), 0), "no nets"),
        (_arm("t", "s", "a", (0.1, 0.2), 0, ndcg=(0.9,)), "different numbers of nets"),
        (_arm("t", "s", "a", (0.1,), 0, kendall=(0.1, 0.2)), "different numbers of nets"),
        (_arm("t", "s", "a", (0.1,), 6), "6 of 5 agents"),
        (_arm("t", "s", "a", (0.1,), 0, agents=0), "0 of 0 agents"),
        (_arm("t", "s", "a", (float("nan"),), 0), "not finite"),
        (_arm("t", "s", "a", (0.1,), 0, criterion="closeness"), "unknown criterion"),
    ],
)
def test_a_bad_arm_is_refused_by_name(arm: ArmInputs, message: str) -> None:
    with pytest.raises(ValueError, match=message) as err:
        arm_row(arm)
    assert str(err.value).startswith("t/s/a: ")


def test_rows_keep_the_task_order_and_the_reports_setting_order() -> None:
    arms = [
        _arm("hopper", "trex_triplet", "trex_triplet", (0.3,), 5),
        _arm("hopper", "thesis", "pair", (0.1,), 0),
        _arm("halfcheetah", "thesis", "naive_triplet", (0.5,), 0),
        _arm("hopper", "trex", "trex_pair", (0.4,), 5),
        _arm("halfcheetah", "thesis", "pair", (0.6,), 0),
    ]
    got = [(r.task, r.setting, r.approach) for r in rows(arms)]
    assert got == [
        ("hopper", "trex", "trex_pair"),
        ("hopper", "thesis", "pair"),
        ("hopper", "trex_triplet", "trex_triplet"),
        ("halfcheetah", "thesis", "naive_triplet"),
        ("halfcheetah", "thesis", "pair"),
    ]
    with pytest.raises(ValueError, match="hopper/thesis/pair: given twice"):
        rows([*arms, _arm("hopper", "thesis", "pair", (0.9,), 1)])


def _five(task: str, spearman: list[float], passing: list[int], **kw) -> list[ArmInputs]:  # type: ignore[no-untyped-def]
    return [
        _arm(task, f"s{i}", "pair", (s,), p, **kw)
        for i, (s, p) in enumerate(zip(spearman, passing, strict=True))
    ]


def _found(table, scope: str, metric: str):  # type: ignore[no-untyped-def]
    (c,) = [c for c in correlations(table) if c.scope == scope and c.metric == metric]
    return c


def test_the_correlation_across_arms_and_when_there_is_none() -> None:
    # five arms: ranks of x 0..4; y = 0, 0, 2, 5, 5 of 5 (ties share ranks 0.5, 0.5, 2, 3.5, 3.5)
    a = _five("a", [0.1, 0.2, 0.3, 0.4, 0.5], [0, 0, 2, 5, 5])
    c = _found(rows(a), "a", "spearman")
    assert c.n == 5 and c.missing is None
    x, y = [0, 1, 2, 3, 4], [0.5, 0.5, 2, 3.5, 3.5]
    mx, my = sum(x) / 5, sum(y) / 5
    cov = sum((i - mx) * (j - my) for i, j in zip(x, y, strict=True))
    expected = cov / math.sqrt(sum((i - mx) ** 2 for i in x) * sum((j - my) ** 2 for j in y))
    assert math.isclose(c.rho, expected)
    # NDCG follows Spearman here (0.5 + s / 2): the same ρ
    assert math.isclose(_found(rows(a), "a", "ndcg").rho, expected)
    # Kendall's τ is in no arm's file
    assert _found(rows(a), "a", "kendall").missing == "not in every arm's ranking file"
    # four arms: none, and n said
    few = _found(rows(a[:4]), "a", "spearman")
    assert few.rho is None and few.n == 4 and "fewer than 5" in few.missing
    # every arm fails: no ρ
    flat = _five("b", [0.1, 0.2, 0.3, 0.4, 0.5], [0] * 5)
    assert "same fraction" in _found(rows(flat), "b", "spearman").missing
    # pooled over tasks only with more than one task, over every arm
    both = rows(a + flat)
    assert _found(both, ALL_TASKS, "spearman").n == 10
    assert not [c for c in correlations(rows(a)) if c.scope == ALL_TASKS]


def test_the_table_shows_kendall_only_where_a_file_holds_it() -> None:
    table = rows(
        [
            _arm("hopper", "trex", "trex_pair", (0.6, 0.8), 4, kendall=(0.5, 0.7)),
            _arm("hopper", "thesis", "pair", (-0.2,), 0, agents=3),
            _arm("snake", "main", "pair", (0.9,), 0, criterion="walks"),
        ]
    )
    text = render_markdown(
        table, correlations(table), {"hopper": ["a.json"]}, {"hopper": ["abcdef123"]}, "x", "f.png"
    )
    assert text.startswith("# Does ranking quality predict RL success?\n")
    assert "| 1 | hopper | trex | trex_pair | 2 | 0.70 [0.60, 0.80] | 0.85 [0.80, 0.90] | " in text
    assert "| 0.60 [0.50, 0.70] | 5 | 4 | 0.80 |" in text
    assert (
        "| hopper | thesis | pair | 1 | -0.20 [-0.20, -0.20] | 0.40 [0.40, 0.40] | not in file |"
        in text
    )
    assert "- snake: an agent passes when it walks: study 2's criterion" in text
    assert "- hopper: an agent passes when its true return with the mean action is above" in text
    assert "| hopper | Spearman | 2 | none: 2 arms, fewer than 5 |" in text
    assert "![Does ranking quality predict RL success?](f.png)" in text
    assert "- hopper (ranking files of commit abcdef1): `a.json`" in text
    assert "- snake (ranking files of commit no provenance): " in text
    without = rows([_arm("hopper", "thesis", "pair", (-0.2,), 0)])
    text = render_markdown(without, correlations(without), {}, {}, "x", "f.png")
    assert "Kendall" not in text


def test_the_figure_is_the_same_bytes_twice_and_depends_on_the_rows() -> None:
    table = rows(
        [
            *_five("hopper", [0.1, 0.2, 0.3, 0.4, 0.5], [0, 0, 2, 5, 5]),
            _arm("snake", "main", "pair", (0.9, 0.8), 0, criterion="walks"),
        ]
    )
    png = render_figure(table)
    assert png.startswith(b"\x89PNG\r\n\x1a\n")
    assert render_figure(table) == png
    assert render_figure(table[:-1]) != png
    with pytest.raises(ValueError, match="no rows"):
        render_figure([])


# ---- the command and its stage, on a tiny fixture ------------------------------------


def _write(path: Path, payload: object) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(payload))


def _ranking(approaches: dict[str, list[float]], kendall: bool = False) -> dict:
    nets = {
        a: {
            str(seed): {
                "spearman_test": s,
                "ndcg_test": 0.5 + s / 2,
                **({"kendall_test": s / 2} if kendall else {}),
                "predicted_returns": [0.0, 1.0],
            }
            for seed, s in enumerate(values)
        }
        for a, values in approaches.items()
    }
    return {"nets": nets, "provenance": {"git_commit": "0123456789abcdef"}}


def make_task(results: Path, task: str, not_run: tuple[int, ...] = ()) -> Path:
    """A task's results directory: summary.json's arms and two settings' ranking files."""
    base = results / task
    arms = [
        ("trex", "trex_pair", [0, 1, 2, 3, 4], 4),
        ("thesis", "pair", [0, 1, 2], 0),
        ("thesis", "naive_triplet", [0, 1, 2], 1),
    ]
    question = {
        "arms": [
            {
                "setting": s,
                "approach": a,
                "agents": agents,
                "not_run": list(not_run) if s == "thesis" else [],
                "above_best_demonstration": {"mean_action": above, "sampled": 0},
            }
            for s, a, agents, above in arms
        ]
    }
    _write(base / "summary.json", {"task": task, "question": question})
    _write(base / "ranking" / "trex.json", _ranking({"trex_pair": [0.7, 0.8, 0.6, 0.7, 0.7]}, True))
    _write(
        base / "ranking" / "thesis.json",
        _ranking({"pair": [0.5, 0.6, 0.4], "naive_triplet": [0.1, 0.2, 0.3]}),
    )
    return base


def _invoke(*args: str):  # type: ignore[no-untyped-def]
    return runner.invoke(app, ["ranking-vs-rl", *args])


def _assert_one_line_error(result, named: str, *unwritten: Path) -> None:  # type: ignore[no-untyped-def]
    cli_one_line_exit_2(result, prefix=f"error: {named}: ")
    for path in unwritten:
        assert not path.exists()


def test_the_command_writes_the_table_and_the_figure(tmp_path: Path) -> None:
    results = tmp_path / "results"
    for task in ("halfcheetah", "hopper"):
        make_task(results, task)
    out, figure = results / "ranking_vs_rl.md", results / "ranking_vs_rl.png"
    args = [
        "--task",
        f"halfcheetah={results / 'halfcheetah'}",
        "--task",
        f"hopper={results / 'hopper'}",
    ]
    result = _invoke(*args, "--out", str(out), "--figure", str(figure))
    assert result.exit_code == 0, result.output
    text = out.read_text()
    trex = "| 0.70 [0.60, 0.80] | 0.85 [0.80, 0.90] | 0.35 [0.30, 0.40] | 5 | 4 | 0.80 |"
    assert f"| halfcheetah | trex | trex_pair | 5 {trex}" in text
    naive = "| 0.20 [0.10, 0.30] | 0.60 [0.55, 0.65] | not in file | 3 | 1 | 0.33 |"
    assert f"| hopper | thesis | naive_triplet | 3 {naive}" in text
    assert "(ranking_vs_rl.png)" in text and "commit 0123456" in text
    png = figure.read_bytes()
    assert _invoke(*args, "--out", str(out), "--figure", str(figure)).exit_code == 0
    assert figure.read_bytes() == png and out.read_text() == text


@pytest.mark.parametrize("case", ["summary", "ranking", "not_run", "stray", "approach", "task"])
def test_a_bad_task_exits_2_naming_the_file_and_writes_nothing(tmp_path: Path, case: str) -> None:
    base = make_task(tmp_path / "results", "hopper", not_run=(2,) if case == "not_run" else ())
    named = base / "summary.json"
    if case == "summary":
        named.unlink()
    elif case == "ranking":
        named = base / "ranking" / "thesis.json"
        named.unlink()
    elif case == "stray":
        named = base / "ranking" / "switch_loss.json"
        _write(named, _ranking({"pair": [0.1]}))
    elif case == "approach":
        named = base / "ranking" / "thesis.json"
        _write(named, _ranking({"pair": [0.5]}))
    elif case == "task":
        _write(named, {**json.loads(named.read_text()), "task": "swimmer"})
    out, figure = tmp_path / "o.md", tmp_path / "o.png"
    result = _invoke("--task", f"hopper={base}", "--out", str(out), "--figure", str(figure))
    _assert_one_line_error(result, str(named), out, figure)


# ---- the snake: the main pipeline's files, study 2's walking criterion -----------------


OUTCOMES = [(2.0, 50.0), (0.5, 60.0), (3.0, 31.3)]
"""Agent a's (distance, true return) with the mean action: OUTCOMES[a % 3]. Against the
untrained control's 31.1 +- 0.1 (threshold 31.4) and 1 m: walks, too short, too low."""


def make_snake(
    root: Path,
    metrics_dir: str = "metrics",
    approaches: tuple[str, ...] = ("pair",),
    agents: tuple[int, ...] = (0, 1, 2),
) -> tuple[Path, Path, Path]:
    """Params (``approaches``, ``agents``), a ranking file and metrics under
    ``root/metrics_dir``: the agents' outcomes are :data:`OUTCOMES`."""
    root.mkdir(parents=True, exist_ok=True)
    params = root / "params.yaml"
    overrides = {
        "reward_net": {"approaches": list(approaches)},
        "policy": {"agents": list(agents)},
    }
    params.write_text(yaml.safe_dump(merge_overrides(read_yaml(ROOT / "params.yaml"), overrides)))
    log_std = read_yaml(ROOT / "params.yaml")["policy"]["log_std_init"]
    metrics = root / metrics_dir
    ranking = metrics / "ranking.json"
    nets = {a: [0.9 - 0.1 * i - 0.2 * k for i in range(3)] for k, a in enumerate(approaches)}
    _write(ranking, _ranking({**nets, "stray": [0.1]}))
    episodes = [{"ground_truth_return": r} for r in (31.0, 31.2)]  # mean 31.1, std 0.1
    _write(
        metrics / "control" / "untrained.json",
        {
            "control": "untrained",
            "agent": 0,
            "log_std_init": log_std,
            "protocols": {"mean_action": {"episodes": episodes}},
        },
    )
    for approach in approaches:
        for agent in agents:
            distance, ret = OUTCOMES[agent % 3]
            summary = {"distance_mean": distance, "ground_truth_return_mean": ret}
            _write(
                metrics / "policy" / f"{approach}_{agent}.json",
                {"protocols": {"mean_action": {"summary": summary, "episodes": []}}},
            )
    return params, ranking, metrics


def test_the_snake_counts_walking_agents(tmp_path: Path) -> None:
    params, ranking, metrics = make_snake(tmp_path / "snake")
    base = make_task(tmp_path / "results", "hopper")
    out, figure = tmp_path / "o.md", tmp_path / "o.png"
    snake = [
        "--snake-params",
        str(params),
        "--snake-ranking",
        str(ranking),
        "--snake-metrics",
        str(metrics),
    ]
    result = _invoke("--task", f"hopper={base}", *snake, "--out", str(out), "--figure", str(figure))
    assert result.exit_code == 0, result.output
    pair = "| 0.80 [0.70, 0.90] | 0.90 [0.85, 0.95] | not in file | 3 | 1 | 0.33 |"
    text = out.read_text()
    assert f"| snake | main | pair | 3 {pair}" in text
    # the page names the untrained control and the threshold it gave
    note = (
        f"Here policy.min_distance is 1 and the untrained control is "
        f"`{metrics / 'control' / 'untrained.json'}`: one untrained agent, PPO seed 0, at the "
        f"agents' initial log std {read_yaml(ROOT / 'params.yaml')['policy']['log_std_init']:g}, "
        "its 2 mean-action episodes pooled (true return mean "
        "31.100, std 0.100: threshold 31.400); study 2 pooled"
    )
    assert note in text
    # half of the snake's options: refused
    result = _invoke(
        "--task", f"hopper={base}", *snake[:2], "--out", str(out), "--figure", str(figure)
    )
    cli_one_line_exit_2(result, "all three or none", prefix="error: ")
    # an agent not evaluated: the stage names its file
    missing = metrics / "policy" / "pair_2.json"
    missing.unlink()
    out.unlink()
    result = _invoke("--task", f"hopper={base}", *snake, "--out", str(out), "--figure", str(figure))
    _assert_one_line_error(result, str(missing), out)


@pytest.mark.parametrize(
    ("field", "value", "named"),
    [("control", "ground_truth", "control: 'ground_truth'"), ("agent", -1, "agent: expected")],
)
def test_the_snake_needs_an_untrained_control(tmp_path: Path, field, value, named) -> None:  # type: ignore[no-untyped-def]
    params, ranking, metrics = make_snake(tmp_path / "snake")
    control = metrics / "control" / "untrained.json"
    _write(control, {**json.loads(control.read_text()), field: value})
    out, figure = tmp_path / "o.md", tmp_path / "o.png"
    result = _invoke(
        "--task", f"hopper={make_task(tmp_path / 'results', 'hopper')}",
        "--snake-params", str(params), "--snake-ranking", str(ranking),
        "--snake-metrics", str(metrics), "--out", str(out), "--figure", str(figure),
    )  # fmt: skip
    _assert_one_line_error(result, str(control), out, figure)
    assert named in result.output


# ---- the cross-task pipeline's stage (cross_task/dvc.yaml), all four tasks -----------

CROSS_TASK = yaml.safe_load((ROOT / "cross_task" / "dvc.yaml").read_text())["stages"][
    "ranking_vs_rl"
]


def make_repository(root: Path) -> Path:
    """The files the stage reads, laid out as in the repository (the calibration's three
    tasks, the snake's params and metrics with the repository's approaches and agents);
    returns the stage's directory."""
    for task in ("halfcheetah", "hopper", "swimmer"):
        make_task(root / "calibration" / "results", task)
    p = read_yaml(ROOT / "params.yaml")
    approaches = tuple(p["reward_net"]["approaches"])
    make_snake(root, "repro/metrics", approaches, tuple(p["policy"]["agents"]))
    stage_dir = root / "cross_task"
    stage_dir.mkdir()
    return stage_dir


def _read_files(text: str) -> set[str]:
    """The paths of the page's "Files read" list."""
    listed = text.split("Files read", 1)[1]
    return {p for line in listed.splitlines() for p in line.split("`")[1::2]}


def test_the_cross_task_stage_covers_all_four_tasks_and_reads_its_deps(
    monkeypatch,  # type: ignore[no-untyped-def]
    tmp_path: Path,
) -> None:
    words = shlex.split(CROSS_TASK["cmd"])
    assert words[:2] == ["repro", "ranking-vs-rl"]
    monkeypatch.chdir(make_repository(tmp_path))
    result = runner.invoke(app, words[1:])
    assert result.exit_code == 0, result.output
    text = Path("results/ranking_vs_rl.md").read_text()
    assert Path("results/ranking_vs_rl.png").read_bytes().startswith(b"\x89PNG")
    for task in ("halfcheetah", "hopper", "swimmer"):
        assert f"| {task} | thesis | naive_triplet | 3 |" in text
    approaches = read_yaml(ROOT / "params.yaml")["reward_net"]["approaches"]
    for approach in approaches:  # 5 agents, agents 0 and 3 walk
        assert f"| snake | main | {approach} | 3 |" in text
    assert text.count("| 5 | 2 | 0.40 |") == len(approaches)
    assert "untrained control is `../repro/metrics/control/untrained.json`" in text
    assert "| all tasks | Spearman | " in text
    # the deps are exactly the files read: each one read is a dep or under one, and each
    # data dep (not a source file) holds a file that was read
    read = _read_files(text)
    assert {"../params.yaml", "../repro/metrics/policy/pair_4.json"} <= read
    read.remove("../params.yaml")  # a params dep (its keys), not a file dep
    deps = [d for d in CROSS_TASK["deps"] if not d.startswith("../src/")]
    covered = lambda f, d: f == d or f.startswith(d + "/")  # noqa: E731
    assert {f for f in read if not any(covered(f, d) for d in deps)} == set()
    assert [d for d in deps if not any(covered(f, d) for f in read)] == []
    params = CROSS_TASK["params"][0]["../params.yaml"]
    assert {"reward_net.approaches", "policy.agents", "policy.min_distance"} <= set(params)


@pytest.mark.parametrize(
    "missing",
    [
        "../repro/metrics/ranking.json",
        "../repro/metrics/control/untrained.json",
        "../repro/metrics/policy/naive_triplet_4.json",
        "../calibration/results/swimmer/summary.json",
    ],
)
def test_the_cross_task_stage_names_a_missing_file_and_writes_nothing(
    monkeypatch,  # type: ignore[no-untyped-def]
    tmp_path: Path,
    missing: str,
) -> None:
    assert missing in CROSS_TASK["deps"]
    monkeypatch.chdir(make_repository(tmp_path))
    Path(missing).unlink()
    result = runner.invoke(app, shlex.split(CROSS_TASK["cmd"])[1:])
    _assert_one_line_error(
        result, missing, Path("results/ranking_vs_rl.md"), Path("results/ranking_vs_rl.png")
    )
    assert result.output.strip() == f"error: {missing}: file is missing"
