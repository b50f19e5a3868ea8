"""The initial-std rule of docs/rl.md (issue 29, item 1): studies/initial_std/compare.py."""

from __future__ import annotations

import importlib.util
import json
import shutil
import sys
from pathlib import Path

import pytest
import yaml
from hypothesis import given
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location(
    "initial_std", ROOT / "studies/initial_std/compare.py"
)
assert _spec is not None and _spec.loader is not None
compare = importlib.util.module_from_spec(_spec)
sys.modules["initial_std"] = compare  # dataclasses look their module up
_spec.loader.exec_module(compare)


def _closeness(d: float, c: int) -> object:
    return compare.Closeness(log_std_init=0.0, d=d, c=c, c_of=110, tau={}, tau_printed={})


small = st.floats(min_value=0, max_value=2, allow_nan=False)
cells = st.integers(min_value=0, max_value=110)


@given(small, cells, small, cells)
def test_the_default_stays_only_where_it_dominates(d0: float, c0: int, d1: float, c1: int) -> None:
    winner = compare.decide(_closeness(d0, c0), _closeness(d1, c1))
    dominates = d0 <= d1 and c0 >= c1 and (d0 < d1 or c0 > c1)
    assert winner == (compare.DEFAULT_NAME if dominates else compare.CHALLENGER)


def test_ties_and_trade_offs_go_to_ppo1s_std() -> None:
    assert compare.decide(_closeness(0.1, 50), _closeness(0.1, 50)) == compare.CHALLENGER
    assert compare.decide(_closeness(0.05, 40), _closeness(0.1, 50)) == compare.CHALLENGER
    assert compare.decide(_closeness(0.1, 51), _closeness(0.1, 50)) == compare.DEFAULT_NAME


def test_relative_error_mean() -> None:
    assert compare.relative_error_mean([110.0, 4.0], [100.0, 5.0]) == pytest.approx(0.15)
    with pytest.raises(ValueError):
        compare.relative_error_mean([1.0], [1.0, 2.0])


def _checkout(tmp_path: Path, name: str, log_std_init: float, **extra: object) -> Path:
    """A candidate: the committed metrics of this repository with its params' std set."""
    out = tmp_path / name
    (out / "repro").mkdir(parents=True)
    shutil.copytree(ROOT / "repro/metrics", out / "repro/metrics")
    data = yaml.safe_load((ROOT / "params.yaml").read_text(encoding="utf-8"))
    data["demonstrator"]["log_std_init"] = data["policy"]["log_std_init"] = log_std_init
    for key, value in extra.items():
        data["policy"][key] = value
    (out / "params.yaml").write_text(yaml.safe_dump(data), encoding="utf-8")
    return out


def test_the_committed_metrics_give_a_tie_that_std_1_wins(tmp_path: Path) -> None:
    a, b = _checkout(tmp_path, "a", -1.0), _checkout(tmp_path, "b", 0.0)
    out = tmp_path / "results"
    args = ["--candidate", f"std_0.37={a}", "--candidate", f"std_1.0={b}", "--out", str(out)]
    assert compare.main(args) == 0
    record = json.loads((out / "decision.json").read_text(encoding="utf-8"))
    assert record["winner"] == "std_1.0"  # the same metrics: a tie
    both = record["candidates"]
    assert both["std_0.37"]["d"] == both["std_1.0"]["d"] > 0
    assert 0 < both["std_0.37"]["c"] <= both["std_0.37"]["c_of"]
    assert len(both["std_0.37"]["tau"]) == 4
    assert "Winner by the rule: std_1.0" in (out / "README.md").read_text(encoding="utf-8")


def test_bad_candidates_exit_2_and_write_nothing(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    a = _checkout(tmp_path, "a", -1.0)
    other = _checkout(tmp_path, "other", 0.0, total_timesteps=1000)
    out = tmp_path / "results"
    for args, problem in (
        (["--candidate", f"std_9={a}"], "expected std_0.37=DIR"),
        (["--candidate", f"std_0.37={a}"], "need both"),
        (["--candidate", f"std_0.37={a}", "--candidate", f"std_1.0={other}"], "more than"),
        (["--candidate", f"std_0.37={a}", "--candidate", f"std_1.0={tmp_path}/x"], "x/params"),
    ):
        assert compare.main([*args, "--out", str(out)]) == 2
        (line,) = capsys.readouterr().err.strip().splitlines()
        assert problem in line, line
        assert not out.exists()


def test_the_committed_decision_is_what_the_committed_candidates_give(tmp_path: Path) -> None:
    results = ROOT / "studies/initial_std/results"
    out = tmp_path / "again"
    args = [f"--candidate=std_0.37={results / 'std_0.37'}",
            f"--candidate=std_1.0={results / 'std_1.0'}", "--out", str(out)]  # fmt: skip
    assert compare.main(args) == 0
    for name in ("decision.json", "README.md"):
        assert (out / name).read_bytes() == (results / name).read_bytes(), name
    assert json.loads((out / "decision.json").read_text(encoding="utf-8"))["winner"] == "std_1.0"
