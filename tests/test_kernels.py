"""The AVX2 kernel pins of every stage process (issue 29, item 4; snake_trex._kernels)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import ROOT
from snake_trex._kernels import AVX2_KERNELS, cpu_has, kernel_pins

AVX2_CPU = "processor\t: 0\nflags\t\t: fpu sse4_2 avx avx2 fma f16c\n"
OLD_CPU = "processor\t: 0\nflags\t\t: fpu sse4_2 avx\n"


def test_every_library_is_pinned_before_it_loads() -> None:
    assert kernel_pins({}, {}, AVX2_CPU) == dict(AVX2_KERNELS)
    assert set(AVX2_KERNELS) == {
        "ATEN_CPU_CAPABILITY",
        "MKL_CBWR",
        "ONEDNN_MAX_CPU_ISA",
        "OPENBLAS_CORETYPE",
        "NPY_DISABLE_CPU_FEATURES",
    }


@pytest.mark.parametrize("module", ["numpy", "torch"])
def test_nothing_is_pinned_once_a_library_is_loaded(module: str) -> None:
    assert kernel_pins({}, {module: object()}, AVX2_CPU) == {}


def test_the_users_variables_and_an_old_cpu_are_left_alone() -> None:
    pins = kernel_pins({"ATEN_CPU_CAPABILITY": "default"}, {}, AVX2_CPU)
    assert "ATEN_CPU_CAPABILITY" not in pins and len(pins) == len(AVX2_KERNELS) - 1
    assert kernel_pins({}, {}, OLD_CPU) == {}
    assert kernel_pins({"SNAKE_TREX_NATIVE_KERNELS": "1"}, {}, AVX2_CPU) == {}
    assert kernel_pins({}, {}, "") == {}
    assert cpu_has(("avx2", "fma"), AVX2_CPU) and not cpu_has(("avx2",), OLD_CPU)


def _child(code: str, **env: str) -> dict[str, object]:
    clean = {k: v for k, v in os.environ.items() if k not in AVX2_KERNELS}
    done = subprocess.run(
        [sys.executable, "-c", code],
        env={**clean, **env},
        capture_output=True,
        text=True,
        check=True,
    )
    return json.loads(done.stdout.strip().splitlines()[-1])


REPORT = (
    "import json, os, torch; "
    "from snake_trex.pipeline.provenance import kernel_record; "
    "print(json.dumps({'env': kernel_record()['env'], "
    "'aten': torch.backends.cpu.get_cpu_capability()}))"
)


@pytest.mark.skipif(
    not cpu_has(("avx2", "fma"), Path("/proc/cpuinfo").read_text(encoding="utf-8")),
    reason="the pins apply to CPUs with AVX2 and FMA",
)
def test_a_stage_process_runs_the_avx2_kernels_and_records_them() -> None:
    pinned = _child("import snake_trex; " + REPORT)
    assert pinned["aten"] == "AVX2"
    assert all(pinned["env"][name] == value for name, value in AVX2_KERNELS.items())
    user = _child("import snake_trex; " + REPORT, ATEN_CPU_CAPABILITY="default")
    assert user["aten"] == "DEFAULT" and user["env"]["ATEN_CPU_CAPABILITY"] == "default"
    native = _child("import snake_trex; " + REPORT, SNAKE_TREX_NATIVE_KERNELS="1")
    assert native["env"].pop("SNAKE_TREX_NATIVE_KERNELS") == "1"
    assert set(native["env"].values()) == {"unset"}
    late = _child("import numpy; import snake_trex; " + REPORT)
    assert late["env"]["OPENBLAS_CORETYPE"] == "unset"


def test_every_benchmark_loads_the_package_before_the_libraries_it_pins() -> None:
    """A benchmark times what the stages run: ``snake_trex`` (its kernel pins) is imported
    before numpy, torch, gymnasium, mujoco or stable-baselines3 at module level."""
    import ast

    pinned = {"numpy", "torch", "gymnasium", "mujoco", "stable_baselines3"}
    for path in sorted((ROOT / "benchmarks").glob("*.py")):
        order = []
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.Import):
                order += [alias.name.split(".")[0] for alias in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                order.append(node.module.split(".")[0])
        libraries = [i for i, name in enumerate(order) if name in pinned]
        if libraries:
            assert "snake_trex" in order, path.name
            assert order.index("snake_trex") < libraries[0], path.name
