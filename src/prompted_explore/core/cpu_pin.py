"""One numeric code path per CPU level, chosen before torch or numpy pick their own.

torch, MKL, oneDNN, numpy and numpy's OpenBLAS each dispatch on the CPU they find: torch's ATen kernels
come in a ``DEFAULT`` / ``AVX2`` / ``AVX512`` family, MKL's GEMM in per-ISA branches, numpy's ufuncs in
SIMD variants, OpenBLAS in per-microarchitecture kernel sets. Each rounds differently, and SAC on a
chaotic physics simulator turns a last-bit difference into another run: on an AMD EPYC (AVX2) the same
fingerprint shape gave success 0.667 / 2.0 steps with ``ATEN_CPU_CAPABILITY=avx2`` and 0.333 / 1.0 with
``default`` (issue 24). So the package pins every such choice at its first import
(``prompted_explore/__init__`` runs ``apply`` before it imports anything else) and writes the settings
into ``os.environ``, so that every process started from here (joblib/loky workers, submitit jobs,
subprocesses) inherits them. The pin is *forced*: a value the caller set is replaced, since that value
is what would make two machines differ.

``PROMPTED_EXPLORE_CPU_PIN`` picks the level (docs/reproducibility.md has the measurements):

- ``avx2`` (default): every library on its AVX2 + FMA path (x86-64-v3), which llama.cpp's build needs
  anyway. torch's, numpy's and OpenBLAS's AVX2 code is the same code on Intel and AMD; MKL's AVX2
  branch is reproducible across Intel CPUs, while on other vendors MKL ignores it (Intel's CNR
  documentation): there GEMMs round otherwise — measured on an AMD EPYC on 2026-12-18, where a run's numbers
  differ from the Intel machine's. The training loop runs 12 % slower here.
- ``strict``: the x86-64 baseline everywhere (torch DEFAULT, MKL's COMPATIBLE branch); the training loop runs
  2.0x slower here, so it is not the default. It does not make AMD equal Intel either (the same
  measurement): neither level gives one set of numbers across vendors.

So the pin's promise is per *numeric domain* (``numeric_domain``): the pin level, the vendor, and outside Intel
the widest ISA MKL may choose by itself. Two CPUs of one domain give the same bits; runs and test fingerprints
name their domain.
- ``off``: each library's own choice (benchmarks; a run records the level it ran under).

The variables only act if they are set before the library reads them, so ``verify`` checks what the
libraries actually do: a run fails before any work if torch or numpy runs another path (e.g. a script
imported numpy before ``prompted_explore``, or the CPU lacks AVX2).

Not pinned, and why: llama.cpp is compiled for one ISA by ``make install`` (``GGML_NATIVE=OFF``,
AVX2 + FMA + F16C, no AVX-512, no AMX), so it has no runtime choice. PyBullet has no runtime
dispatch. glibc's libm picks its FMA variants by CPU; every AVX2 CPU has FMA.
"""

from __future__ import annotations

import os
import platform
import sys

PIN_SWITCH = "PROMPTED_EXPLORE_CPU_PIN"
DEFAULT_LEVEL = "avx2"
_THREADS = {  # a run sets torch's intra-op threads from algo.torch_threads; what runs before it, and
    # numpy's BLAS, uses one, so that a reduction's split never depends on the core count
    "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
# numpy 2.4 names its dispatch targets by level (X86_V3 = AVX2 + FMA, X86_V4 = AVX-512); its V4 exp,
# log1p, tanh and arctan2 round differently from the V3 ones, and those from the baseline (measured here)
LEVELS = {
    "avx2": {
        "ATEN_CPU_CAPABILITY": "avx2",  # torch's kernel family
        "MKL_CBWR": "AVX2",  # MKL's conditional numerical reproducibility branch
        "ONEDNN_MAX_CPU_ISA": "AVX2",
        "NPY_DISABLE_CPU_FEATURES": "X86_V4 AVX512_ICL AVX512_SPR",
        "OPENBLAS_CORETYPE": "Haswell",  # numpy's OpenBLAS kernels (SkylakeX / Zen ... otherwise)
        **_THREADS,
    },
    "strict": {
        "ATEN_CPU_CAPABILITY": "default",
        "MKL_CBWR": "COMPATIBLE",
        "ONEDNN_MAX_CPU_ISA": "SSE41",
        "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR",
        "OPENBLAS_CORETYPE": "Nehalem",
        **_THREADS,
    },
}
VARIABLES = tuple(LEVELS[DEFAULT_LEVEL])


class CpuPinError(RuntimeError):
    """A library runs another code path than the pin's: its numbers would depend on this CPU."""


def level() -> str:
    """The pin level in force: ``avx2``, ``strict`` or ``off`` (an unknown value fails loudly)."""
    value = os.environ.get(PIN_SWITCH, DEFAULT_LEVEL).strip().lower() or DEFAULT_LEVEL
    if value not in (*LEVELS, "off"):
        raise CpuPinError(f"{PIN_SWITCH}={value!r}: use one of {', '.join((*LEVELS, 'off'))}")
    return value


def enabled() -> bool:
    return level() != "off"


def pin() -> dict[str, str]:
    """The variables of the level in force (empty when off)."""
    return dict(LEVELS.get(level(), {}))


def worker_env() -> dict[str, str]:
    """What a worker process of a cluster needs in its environment *before* it imports numpy or torch: the level in
    force and its variables. A Ray worker is started by the cluster's raylet, not by the launching process, and may
    import numpy before the job's code runs, so the pin must reach it at its start (Ray's ``runtime_env``,
    conf/hydra/launcher/ray.yaml); a pin applied when the job imports prompted_explore is too late there."""
    return {PIN_SWITCH: level(), **pin()}


def apply() -> None:
    """Write the pin into this process's environment (inherited by every child). Raises only for an
    unknown level; a library already loaded is ``verify``'s to report, where a run starts."""
    os.environ.update(pin())


def _numpy_features_left() -> list[str]:
    """numpy's SIMD targets still enabled that the pin disables (empty when numpy is not loaded or is
    pinned). numpy reads NPY_DISABLE_CPU_FEATURES once, when it is first imported."""
    np_core = sys.modules.get("numpy._core._multiarray_umath")
    off = set(pin().get("NPY_DISABLE_CPU_FEATURES", "").split())
    if np_core is None or not off:
        return []
    return sorted(f for f in np_core.__cpu_dispatch__ if np_core.__cpu_features__.get(f) and f in off)


def verify() -> None:
    """Raise ``CpuPinError`` if the pin is on but torch or numpy run another code path."""
    if not enabled():
        return
    want = pin()["ATEN_CPU_CAPABILITY"].upper()
    problems = []
    if "torch" in sys.modules:
        cap = sys.modules["torch"].backends.cpu.get_cpu_capability()
        if cap != want:
            problems.append(f"torch runs its {cap} kernels, not {want}" +
                            (" (this CPU lacks AVX2: set PROMPTED_EXPLORE_CPU_PIN=strict)" if cap == "DEFAULT" else ""))
    left = _numpy_features_left()
    if left:
        problems.append(f"numpy runs its {' '.join(left)} variants")
    if problems:
        raise CpuPinError("; ".join(problems) + f": prompted_explore's CPU pin ({PIN_SWITCH}={level()}) did not reach "
                          "the library. Import prompted_explore before numpy and torch, or set "
                          f"{PIN_SWITCH}=off to run unpinned (the run's numbers then depend on this CPU).")


def _cpuinfo(key: str) -> str | None:
    """The first /proc/cpuinfo value of ``key`` (its first CPU's), or None where there is none."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith(key):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def cpu_model() -> str:
    return _cpuinfo("model name") or platform.processor() or platform.machine()


def cpu_vendor() -> str:
    """/proc/cpuinfo's vendor_id (GenuineIntel, AuthenticAMD, ...), or "" where there is none."""
    return _cpuinfo("vendor_id") or ""


def _has_avx512f() -> bool:
    return "avx512f" in (_cpuinfo("flags") or "").split()


def numeric_domain() -> str:
    """The CPUs on which this process's code path gives the same bits as here: ``avx2-intel`` (every Intel
    CPU with AVX2: MKL honours ``MKL_CBWR`` there), ``avx2-amd-avx2`` / ``avx2-amd-avx512`` (MKL ignores the pin
    on other vendors and picks its branch by itself, at most the ISA it finds), ``strict-...`` likewise, and
    ``off-<cpu model>`` unpinned (each library's own choice: only this CPU model)."""
    vendor = {"GenuineIntel": "intel", "AuthenticAMD": "amd"}.get(cpu_vendor(), cpu_vendor().lower() or "unknown")
    if not enabled():
        return f"off-{cpu_model()}"
    return f"{level()}-{vendor}" if vendor == "intel" else f"{level()}-{vendor}-{'avx512' if _has_avx512f() else 'avx2'}"


def in_force() -> dict[str, str]:
    """What decides this process's numbers: the pin's state, the torch kernel family in force, numpy's
    enabled SIMD variants, the CPU. Imports torch and numpy (call it where a run starts, after ``verify``)."""
    import torch
    from numpy._core import _multiarray_umath as np_core

    np_simd = [f for f in np_core.__cpu_dispatch__ if np_core.__cpu_features__.get(f)]
    return {
        "cpu_pin": level(),
        "cpu_model": cpu_model(),
        "numeric_domain": numeric_domain(),
        "cpu_count": str(len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()),
        "torch_cpu_capability": torch.backends.cpu.get_cpu_capability(),
        "torch_threads": str(torch.get_num_threads()),
        "numpy_simd": " ".join(np_simd) or "baseline",
        **{f"env.{k}": os.environ.get(k, "") for k in VARIABLES},
    }
