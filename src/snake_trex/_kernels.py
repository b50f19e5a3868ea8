"""The arithmetic kernels every stage runs, held at one instruction set (issue 29, item 4).

torch (ATen's own kernels, MKL, oneDNN) and numpy (OpenBLAS, its own SIMD loops) choose
their kernels by the CPU when they load: on an AVX-512 CPU other kernels than on an AVX2
one, and other floating-point sums, so a reward net or an agent trained on the same inputs has other
bytes (measured: ``benchmarks/matmul_bytes.py``; docs/pipeline.md, "Same bytes on
another machine"). :func:`pin_kernels` sets each library's own variable before either
loads (:data:`AVX2_KERNELS`), so every x86-64 CPU with AVX2 and FMA runs the kernels this
project's results were computed with. It runs when the package is imported, only if
neither numpy nor torch is loaded yet (later it would change nothing), never overrides
a variable the user set, and leaves a CPU without AVX2 and FMA alone
(``SNAKE_TREX_NATIVE_KERNELS=1`` turns it off). What each process
ran with is recorded in every stage's provenance (``kernels``).

No numpy, no torch here: this module must import before them.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping, MutableMapping

AVX2_KERNELS: Mapping[str, str] = {
    "ATEN_CPU_CAPABILITY": "avx2",  # ATen's element-wise ops, reductions, Adam
    "MKL_CBWR": "COMPATIBLE",  # torch's BLAS: the one code path of every x86 CPU, any vendor
    "ONEDNN_MAX_CPU_ISA": "AVX2",  # oneDNN (no bfloat16 or AMX products)
    "OPENBLAS_CORETYPE": "Haswell",  # numpy's BLAS (the numpy PPO update)
    # numpy's own SIMD loops (tanh, exp, ... of the numpy PPO and R̂): no AVX-512 targets
    "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
}
"""Each library's variable and its value: AVX2 (with FMA: Haswell) for ATen, oneDNN,
OpenBLAS and numpy's own SIMD loops (numpy 2.4's target names), whose kernels are the
same code on every vendor's CPU; MKL's conditional numerical reproducibility in its
``COMPATIBLE`` mode, since its ``AVX2`` mode holds only on Intel CPUs (on others MKL falls
back to its ``AUTO`` branch; Intel's oneMKL guide, "Getting Started with Conditional
Numerical Reproducibility"). Cost, measured: MKL's compatible path takes 2.36 x the CPU
time of a snake reward net's epoch (docs/pipeline.md)."""

REQUIRED_FLAGS: tuple[str, ...] = ("avx2", "fma")
NATIVE_VARIABLE = "SNAKE_TREX_NATIVE_KERNELS"
"""Set to ``1``, the libraries choose their own kernels (``benchmarks/matmul_bytes.py``'s
unrestricted path; results then depend on the CPU)."""


def cpuinfo_field(cpuinfo: str, name: str) -> str | None:
    """The first processor's ``name`` field of ``/proc/cpuinfo`` text, None if absent."""
    for line in cpuinfo.splitlines():
        key, sep, value = line.partition(":")
        if sep and key.strip().lower() == name:
            return value.strip()
    return None


def cpu_has(flags: tuple[str, ...], cpuinfo: str) -> bool:
    """Whether the first ``flags`` line of ``/proc/cpuinfo`` text lists every flag."""
    present = cpuinfo_field(cpuinfo, "flags")
    return present is not None and set(flags) <= set(present.split())


def kernel_pins(
    environ: Mapping[str, str], loaded: Mapping[str, object], cpuinfo: str
) -> dict[str, str]:
    """The variables :func:`pin_kernels` sets: none once numpy or torch is loaded, on a CPU
    without AVX2 and FMA or with :data:`NATIVE_VARIABLE` ``=1``, otherwise each of
    :data:`AVX2_KERNELS` the user left unset."""
    if "numpy" in loaded or "torch" in loaded or environ.get(NATIVE_VARIABLE) == "1":
        return {}
    if not cpu_has(REQUIRED_FLAGS, cpuinfo):
        return {}
    return {name: value for name, value in AVX2_KERNELS.items() if name not in environ}


def pin_kernels(environ: MutableMapping[str, str] = os.environ) -> dict[str, str]:
    """Set the AVX2 kernel variables in ``environ`` (module docstring); the ones set."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as handle:
            cpuinfo = handle.read()
    except OSError:
        return {}
    pins = kernel_pins(environ, sys.modules, cpuinfo)
    environ.update(pins)
    return pins
