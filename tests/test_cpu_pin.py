"""The CPU pin (``cpu_pin``) holds: whatever kernel family the caller asks torch for, a run computes
on the pinned one and gives the same metrics; without the pin torch follows the caller (so the
equality is the pin's doing, not this CPU's); a library loaded before the pin fails the run."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from prompted_explore.core import cpu_pin
from prompted_explore.core.run_environment import PACKAGES, environment, write_meta

TESTS = Path(__file__).resolve().parent


def _cpu_flags() -> set[str]:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def supported_capabilities() -> list[str]:
    """The ATEN_CPU_CAPABILITY values this CPU can run (torch's AVX512 family needs F, BW, VL and DQ)."""
    flags, caps = _cpu_flags(), ["default"]
    if {"avx2", "fma"} <= flags:
        caps.append("avx2")
    if {"avx512f", "avx512bw", "avx512vl", "avx512dq"} <= flags:
        caps.append("avx512")
    return caps


def _env(**extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in cpu_pin.VARIABLES and k != cpu_pin.PIN_SWITCH}
    return {**env, **extra}


def _python(code: str, **env: str) -> str:
    done = subprocess.run([sys.executable, "-c", code], env=_env(**env), capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    return done.stdout.strip().splitlines()[-1]


def test_this_process_runs_the_pinned_code_paths():
    import torch

    if not cpu_pin.enabled():
        pytest.skip(f"the suite runs with {cpu_pin.PIN_SWITCH}=off")
    assert {k: os.environ[k] for k in cpu_pin.VARIABLES} == cpu_pin.pin()
    assert torch.backends.cpu.get_cpu_capability() == cpu_pin.pin()["ATEN_CPU_CAPABILITY"].upper()
    assert cpu_pin._numpy_features_left() == []
    cpu_pin.verify()  # raises if not


def test_unpinned_torch_follows_the_caller():
    """The control: with the pin off, the caller's ATEN_CPU_CAPABILITY is what torch runs."""
    caps = supported_capabilities()
    if "avx2" not in caps:
        pytest.skip("this CPU has no AVX2: one torch kernel family only")
    code = "import prompted_explore, torch; print(torch.backends.cpu.get_cpu_capability())"
    assert _python(code, ATEN_CPU_CAPABILITY="default", **{cpu_pin.PIN_SWITCH: "off"}) == "DEFAULT"
    assert _python(code, ATEN_CPU_CAPABILITY="default") == "AVX2"
    assert _python(code, ATEN_CPU_CAPABILITY=caps[-1], **{cpu_pin.PIN_SWITCH: "strict"}) == "DEFAULT"


def test_an_unknown_level_fails_with_the_choices():
    done = subprocess.run([sys.executable, "-c", "import prompted_explore"], env=_env(**{cpu_pin.PIN_SWITCH: "avx9"}),
                          capture_output=True, text=True, timeout=120)
    assert done.returncode != 0 and "avx9" in done.stderr and "strict" in done.stderr


def test_numpy_loaded_before_the_pin_fails_verify():
    code = ("import numpy, prompted_explore\nfrom prompted_explore.core import cpu_pin\n"
            "try:\n    cpu_pin.verify()\nexcept cpu_pin.CpuPinError as e:\n    print('refused:', e)\n"
            "else:\n    print('left:', cpu_pin._numpy_features_left())")
    out = _python(code)
    if out == "left: []":
        pytest.skip("numpy has no SIMD variant above its baseline on this CPU")
    assert out.startswith("refused: numpy runs its") and "Import prompted_explore before numpy" in out, out


def _fingerprint_under(tmp_path, cap: str, level: str) -> dict:
    out = tmp_path / f"{level}_{cap}.json"
    done = subprocess.run([sys.executable, str(TESTS / "run_fingerprint.py"), "--shape", "guided_sac", "--out", str(out)],
                          env=_env(ATEN_CPU_CAPABILITY=cap, **{cpu_pin.PIN_SWITCH: level}), capture_output=True,
                          text=True, timeout=600, cwd=tmp_path)
    assert done.returncode == 0, done.stderr[-3000:]
    got = json.loads(out.read_text())
    runtime = got["runtime"]["guided_sac"]
    assert runtime["runtime.cpu_pin"] == level, cap
    assert runtime["runtime.torch_cpu_capability"] == cpu_pin.LEVELS[level]["ATEN_CPU_CAPABILITY"].upper(), cap
    return got["fingerprints"]["guided_sac"]


@pytest.mark.parametrize("level", ["avx2", "strict"])
def test_the_same_run_under_every_kernel_family_the_caller_sets(tmp_path, level):
    """The fingerprint shape ``guided_sac`` (240 env steps: SAC updates, evaluations, the heuristic
    guide) under each ATEN_CPU_CAPABILITY this CPU supports, set in the caller's environment: the same
    metrics, metric for metric, with torch on the level's family in each; at the default level, equal to
    the committed fingerprint."""
    caps = [c for c in supported_capabilities() if level == "strict" or c != "default"]  # avx2 needs AVX2
    results = {cap: _fingerprint_under(tmp_path, cap, level) for cap in caps}
    first = next(iter(results.values()))
    assert first["metrics"]["eval/success_rate"], "the shape logged no evaluation"
    for cap, got in results.items():
        assert got == first, f"ATEN_CPU_CAPABILITY={cap} gave other metrics than {caps[0]} under the {level} pin"
    if level == cpu_pin.DEFAULT_LEVEL:
        from test_run_fingerprint import committed_fingerprints

        want = committed_fingerprints()["guided_sac"]
        assert first == want, f"the pinned run differs from the committed fingerprint of {cpu_pin.numeric_domain()}"


def test_the_numeric_domain_names_the_level_the_vendor_and_outside_intel_the_isa(monkeypatch):
    monkeypatch.setattr(cpu_pin, "level", lambda: "avx2")
    for vendor, avx512, want in [("GenuineIntel", True, "avx2-intel"), ("GenuineIntel", False, "avx2-intel"),
                                 ("AuthenticAMD", False, "avx2-amd-avx2"), ("AuthenticAMD", True, "avx2-amd-avx512"),
                                 ("", False, "avx2-unknown-avx2")]:
        monkeypatch.setattr(cpu_pin, "cpu_vendor", lambda v=vendor: v)
        monkeypatch.setattr(cpu_pin, "_has_avx512f", lambda a=avx512: a)
        assert cpu_pin.numeric_domain() == want, (vendor, avx512)
    monkeypatch.setattr(cpu_pin, "level", lambda: "off")
    assert cpu_pin.numeric_domain() == f"off-{cpu_pin.cpu_model()}"  # unpinned: one CPU model's own choices


def test_this_cpus_vendor_and_domain_are_read_and_recorded():
    if not Path("/proc/cpuinfo").exists():
        pytest.skip("no /proc/cpuinfo")
    assert cpu_pin.cpu_vendor(), "x86 Linux names its CPU vendor in /proc/cpuinfo"
    assert cpu_pin.numeric_domain().startswith(f"{cpu_pin.level()}-")
    assert environment()["numeric_domain"] == cpu_pin.numeric_domain()  # every run tags it (runtime.numeric_domain)


def test_the_environment_names_versions_cpu_and_code_paths(tmp_path):
    env = environment()
    for name in PACKAGES:
        assert env[f"version.{name}"] not in ("", "not installed"), name
    assert env["cpu_pin"] == cpu_pin.level() and env["cpu_model"]
    assert "AVX2 = 1" in env["llama_cpu_features"] and "LLAMAFILE = 1" not in env["llama_cpu_features"]
    if cpu_pin.enabled():
        assert env["torch_cpu_capability"] == cpu_pin.pin()["ATEN_CPU_CAPABILITY"].upper()
        assert env["env.MKL_CBWR"] == cpu_pin.pin()["MKL_CBWR"]
    meta = json.loads(write_meta(tmp_path / "res", "python x.py", TESTS, wall_time_s=1.0).read_text())
    assert meta["command"] == "python x.py" and meta["wall_time_s"] == 1.0 and len(meta["commit"]) == 40
    assert meta["environment"]["version.torch"].startswith("2.") and meta["date"].startswith("20")


def test_a_resume_in_another_environment_is_logged_and_tagged(tmp_path, caplog):
    from mlflow import MlflowClient

    from prompted_explore.run.context import _check_environment_on_resume
    from prompted_explore.run.recorder import RunRecorder
    from prompted_explore.tracking.metric_buffer import MetricBuffer

    client = MlflowClient(tracking_uri=f"sqlite:///{tmp_path}/mlflow.db")
    run_id = client.create_run(client.create_experiment("resume-environment")).info.run_id
    rec = RunRecorder(tmp_path, client, run_id, MetricBuffer(client, run_id, autocommit=True))
    rec.set_tags({"runtime.cpu_pin": "avx2", "runtime.version.torch": "2.13.0+cpu"})
    with caplog.at_level("WARNING"):
        _check_environment_on_resume(rec, {"runtime.cpu_pin": "strict", "runtime.version.torch": "2.13.0+cpu"})
    _check_environment_on_resume(rec, {"runtime.cpu_pin": "avx2"})  # unchanged: nothing added
    tags = client.get_run(run_id).data.tags
    assert tags["runtime.cpu_pin"] == "avx2"  # the first segment's environment stays
    assert tags["runtime_resumed.cpu_pin"] == "strict" and "runtime_resumed.version.torch" not in tags
    assert "cpu_pin: avx2 -> strict" in caplog.text
