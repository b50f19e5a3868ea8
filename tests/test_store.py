"""The finished stages kept in git (Makefile ``store-save`` / ``store-restore``,
docs/pipeline.md "Finished stages kept in the repository"): a new machine, a clone with
an empty cache and without the run's ``dvc.lock``, restores a finished stage from the
committed store instead of running it, its git-side metrics included."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT, STORE, one_line_exit_2

DVC = str(Path(sys.executable).with_name("dvc"))

STAGE = """\
stages:
  make:
    cmd: python make.py
    deps:
    - make.py
    outs:
    - out
    metrics:
    - metrics.json:
        cache: false
"""

MAKE = """\
import json, pathlib, random
pathlib.Path("out").mkdir(exist_ok=True)
pathlib.Path("out/data.bin").write_bytes(random.randbytes(4096))
pathlib.Path("runs.txt").open("a").write("ran\\n")
json.dump({"size": 4096}, open("metrics.json", "w"))
"""


def _run(cwd: Path, *cmd: str, check: bool = True) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "DVC_NO_ANALYTICS": "1"}
    out = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    assert out.returncode == 0 or not check, (cmd, out.stdout[-2000:], out.stderr[-2000:])
    return out


def _make(
    cwd: Path, target: str, cache: Path, check: bool = True
) -> subprocess.CompletedProcess[str]:
    makefile = str(ROOT / "Makefile")
    return _run(
        cwd, "make", "-s", "-f", makefile, target, f"DVC_CACHE={cache}", f"DVC={DVC}", check=check
    )


@pytest.mark.skipif(not Path(DVC).exists(), reason="dvc is not installed beside this python")
def test_store_carries_finished_stages_to_a_new_machine(tmp_path: Path) -> None:
    first = tmp_path / "first"
    first.mkdir()
    _run(first, "git", "init", "-q")
    _run(first, DVC, "init", "-q")
    (first / "dvc.yaml").write_text(STAGE)
    (first / "make.py").write_text(MAKE)
    (first / ".gitignore").write_text("runs.txt\n")
    _run(first, "git", "add", "-A")
    _run(first, "git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "code")
    cache = tmp_path / "machine1-cache"
    _run(first, DVC, "cache", "dir", "--local", str(cache))
    _run(first, DVC, "repro")
    data = (first / "out" / "data.bin").read_bytes()

    _make(first, "store-save", cache)  # only the store is committed: no dvc.lock, no metrics
    _run(first, "git", "add", STORE)
    _run(first, "git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "store")
    _make(first, "store-save", cache)  # a second save copies nothing new and fails nothing

    second = tmp_path / "second"
    _run(tmp_path, "git", "clone", "-q", str(first), str(second))
    assert not (second / "dvc.lock").exists() and not (second / "metrics.json").exists()
    _make(second, "store-restore", tmp_path / "machine2-cache")
    out = _run(second, DVC, "repro")
    assert "Stage 'make' is cached - skipping run" in out.stdout, out.stdout
    assert not (second / "runs.txt").exists()  # the stage's command never ran here
    assert (second / "out" / "data.bin").read_bytes() == data
    assert (second / "metrics.json").read_text() == (first / "metrics.json").read_text()


def _one_line_naming(out: subprocess.CompletedProcess[str], name: str) -> None:
    """The bad-input rule (``conftest.one_line_exit_2``) on stderr, and nothing on stdout."""
    one_line_exit_2(out.returncode, out.stderr, name)
    assert out.stdout == "", out.stdout


def test_store_save_refuses_a_cache_that_is_not_one(tmp_path: Path) -> None:
    """``store-save`` of a path that holds no DVC cache (or only half of one) fails with
    one line naming DVC_CACHE, and writes no store."""
    half = tmp_path / "half"
    (half / "files").mkdir(parents=True)
    for cache in (tmp_path / "x", half):
        _one_line_naming(_make(tmp_path, "store-save", cache, check=False), f"DVC_CACHE={cache}")
        assert not (tmp_path / STORE).exists()


def test_store_restore_refuses_a_clone_without_a_store(tmp_path: Path) -> None:
    """``store-restore`` where no store was committed fails with one line naming the store,
    and neither makes the cache directory nor points DVC anywhere."""
    cache = tmp_path / "cache"
    _one_line_naming(_make(tmp_path, "store-restore", cache, check=False), f"{STORE}/")
    assert not cache.exists() and not (tmp_path / ".dvc").exists()
