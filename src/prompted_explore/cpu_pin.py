"""One numeric code path on every x86-64 CPU, chosen before torch or numpy pick their own.

torch, MKL, oneDNN and numpy each dispatch on the CPU they find: torch's ATen kernels come in a
``DEFAULT`` / ``AVX2`` / ``AVX512`` family, MKL's GEMM in per-ISA branches, numpy's ufuncs in SIMD
variants (its AVX-512 sin/cos/exp are other code than its baseline ones). Each family rounds
differently, and SAC on a chaotic physics simulator turns a last-bit difference into another run:
measured on an AMD EPYC (AVX2), the same fingerprint shape gave success 0.667 / 2.0 steps with
``ATEN_CPU_CAPABILITY=avx2`` and 0.333 / 1.0 with ``default`` (issue 24). So the package pins every
such choice to the one every x86-64 CPU has, at its first import (``prompted_explore/__init__`` runs
``apply`` before it imports anything else), and writes the settings into ``os.environ``, so that every
process started from here (joblib/loky workers, submitit jobs, subprocesses) inherits them.

The pin is *forced*: a value the caller set is replaced, since that value is what would make two
machines differ. ``PROMPTED_EXPLORE_CPU_PIN=off`` leaves every library its own choice (the benchmarks
compare the two; a run records which was in force). The environment variables only act if they are
set before the library reads them, so ``verify`` checks what the libraries actually do: a run fails
before any work if torch or numpy was loaded unpinned (e.g. a script imported numpy before
``prompted_explore``).

Not pinned, and why: llama.cpp is compiled for one ISA by ``make install`` (``GGML_NATIVE=OFF``,
AVX2 + FMA + F16C, no AVX-512, no AMX), so it has no runtime choice; it needs a CPU with AVX2.
PyBullet has no runtime dispatch. glibc's libm picks its FMA variants by CPU (every AVX2 CPU has
FMA, so the machines measured agree; a pre-AVX2 CPU would take the other variant).
"""

from __future__ import annotations

import os
import platform
import sys

PIN_SWITCH = "PROMPTED_EXPLORE_CPU_PIN"  # "off": no pin (benchmarks only)
TORCH_CAPABILITY = "default"  # the family every x86-64 CPU runs; torch reports it as "DEFAULT"
# numpy's dispatched SIMD targets above its x86-64-v2 baseline (numpy 2.4 names them by level; its
# V3/V4 exp, log1p, tanh, arctan2 round differently from the baseline ones, measured here)
NUMPY_DISABLED = "X86_V3 X86_V4 AVX512_ICL AVX512_SPR"
PIN = {
    "ATEN_CPU_CAPABILITY": TORCH_CAPABILITY,  # torch's kernel family
    "MKL_CBWR": "COMPATIBLE",  # MKL's conditional numerical reproducibility: the SSE2 branch, any vendor
    "ONEDNN_MAX_CPU_ISA": "SSE41",  # oneDNN's lowest ISA
    "NPY_DISABLE_CPU_FEATURES": NUMPY_DISABLED,
    # numpy's OpenBLAS picks a kernel set per CPU (SkylakeX, Haswell, Zen ...; a 3x3 product already
    # rounds differently between them): the SSE4.2 one, numpy's own baseline
    "OPENBLAS_CORETYPE": "Nehalem",
    # intra-op threads: a run sets torch's from algo.torch_threads; what runs before (and numpy's
    # BLAS) uses one, so that a reduction's split never depends on the core count
    "OMP_NUM_THREADS": "1",
    "MKL_NUM_THREADS": "1",
    "OPENBLAS_NUM_THREADS": "1",
}


class CpuPinError(RuntimeError):
    """A library was loaded before the pin reached it: its numbers would depend on this CPU."""


def enabled() -> bool:
    return os.environ.get(PIN_SWITCH, "on").strip().lower() not in ("off", "0", "false", "no")


def apply() -> None:
    """Write the pin into this process's environment (inherited by every child). Never raises: a
    library already loaded is ``verify``'s to report, where a run starts."""
    if enabled():
        os.environ.update(PIN)


def _numpy_features_left() -> list[str]:
    """numpy's dispatched SIMD targets still enabled (empty when numpy is not loaded, or pinned to its
    baseline). numpy reads NPY_DISABLE_CPU_FEATURES once, when it is first imported."""
    np_core = sys.modules.get("numpy._core._multiarray_umath")
    if np_core is None:
        return []
    return sorted(f for f in np_core.__cpu_dispatch__ if np_core.__cpu_features__.get(f))


def verify() -> None:
    """Raise ``CpuPinError`` if the pin is on but torch or numpy run another code path."""
    if not enabled():
        return
    problems = []
    if "torch" in sys.modules:
        cap = sys.modules["torch"].backends.cpu.get_cpu_capability()
        if cap != TORCH_CAPABILITY.upper():
            problems.append(f"torch runs its {cap} kernels, not {TORCH_CAPABILITY.upper()}")
    left = _numpy_features_left()
    if left:
        problems.append(f"numpy runs its {' '.join(left)} variants")
    if problems:
        raise CpuPinError("; ".join(problems) + ": the library was loaded before prompted_explore pinned the CPU's "
                          f"code paths (cpu_pin). Import prompted_explore before numpy and torch, or set {PIN_SWITCH}=off "
                          "to run unpinned (the run's numbers then depend on this CPU).")


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def in_force() -> dict[str, str]:
    """What decides this process's numbers: the pin's state, the torch kernel family in force, numpy's
    enabled SIMD variants, the CPU. Imports torch and numpy (call it where a run starts, after ``verify``)."""
    import torch
    from numpy._core import _multiarray_umath as np_core

    np_simd = [f for f in np_core.__cpu_dispatch__ if np_core.__cpu_features__.get(f)]
    return {
        "cpu_pin": "on" if enabled() else "off",
        "cpu_model": cpu_model(),
        "cpu_count": str(len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()),
        "torch_cpu_capability": torch.backends.cpu.get_cpu_capability(),
        "torch_threads": str(torch.get_num_threads()),
        "numpy_simd": " ".join(np_simd) or "baseline",
        **{f"env.{k}": os.environ.get(k, "") for k in PIN},
    }
