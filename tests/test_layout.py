"""The house rules the README states, checked on the source: lower layers never import higher ones,
and no function is longer than 80 lines."""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "prompted_explore"
# rank of each part of the package: a module may import only parts of the same or a lower rank
RANK = {
    "core": 0,
    "envs": 1,
    "guidance": 2, "shaping": 2,
    "agents": 3, "evaluation": 3, "tracking": 3,
    "run": 4,
    "train": 5, "demo": 5,
    "analysis": 6,
    "campaign": 7,
}


def _part(module: str) -> str:
    """The package part of a module path relative to prompted_explore ("run.phases" -> "run")."""
    return module.split(".")[0]


def _imports(path: Path) -> set[str]:
    """prompted_explore.* modules imported anywhere in the file (function-level imports included)."""
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("prompted_explore."):
            found.add(node.module)
        elif isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.startswith("prompted_explore.")}
    return found


def violations(src: Path) -> list[str]:
    wrong = []
    for path in src.rglob("*.py"):
        rel = path.relative_to(src)
        own = rel.parts[0] if len(rel.parts) > 1 else rel.stem
        if own == "__init__":
            continue
        assert own in RANK, f"{rel}: a new part of the package needs a rank in this test ({own})"
        for module in _imports(path):
            other = _part(module.removeprefix("prompted_explore."))
            assert other in RANK, f"{rel} imports {module}, a part without a rank"
            if RANK[other] > RANK[own]:
                wrong.append(f"{rel} imports {module}")
    return wrong


def test_lower_layers_never_import_higher_ones():
    assert not violations(SRC), violations(SRC)


def test_no_function_is_longer_than_80_lines():
    long = [f"{p.relative_to(SRC)}:{n.lineno} {n.name} ({n.end_lineno - n.lineno + 1} lines)"
            for p in SRC.rglob("*.py") for n in ast.walk(ast.parse(p.read_text()))
            if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef) and n.end_lineno - n.lineno + 1 > 80]
    assert not long, long


def test_the_checker_sees_a_violation(tmp_path):
    """The layering check can fail: a lower layer importing a higher one, even inside a function, is caught."""
    (tmp_path / "agents").mkdir()
    (tmp_path / "agents" / "bad.py").write_text("def f():\n    from prompted_explore.run.phases import plan\n")
    (tmp_path / "agents" / "good.py").write_text("from prompted_explore.envs.env import PushGraspEnv\n")
    assert violations(tmp_path) == ["agents/bad.py imports prompted_explore.run.phases"]


def test_no_function_of_the_run_orchestration_is_longer_than_60_lines():
    files = [*(SRC / "run").glob("*.py"), SRC / "train.py"]
    long = [f"{p.relative_to(SRC)}:{n.lineno} {n.name} ({n.end_lineno - n.lineno + 1} lines)"
            for p in files for n in ast.walk(ast.parse(p.read_text()))
            if isinstance(n, ast.FunctionDef | ast.AsyncFunctionDef) and n.end_lineno - n.lineno + 1 > 60]
    assert not long, long


# MLflow's fluent calls, which act on an implicit "active run" (process-global state)
FLUENT = {"log_metric", "log_metrics", "log_param", "log_params", "set_tag", "set_tags", "log_artifact", "log_artifacts",
          "start_run", "end_run", "active_run", "flush_async_logging", "log_dict", "log_text"}


def implicit_run_calls(paths) -> list[str]:
    """``mlflow.<fluent>(...)`` or ``import_mlflow().<fluent>(...)`` calls, and module-level MetricBuffer
    instances, in ``paths``: what the run recorder (run/recorder.py) replaces."""
    found = []
    for path in paths:
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(f := node.func, ast.Attribute) and f.attr in FLUENT:
                base = f.value
                if (isinstance(base, ast.Name) and base.id == "mlflow") or (
                        isinstance(base, ast.Call) and getattr(base.func, "id", "") == "import_mlflow"):
                    found.append(f"{path.name}:{node.lineno} {f.attr}")
        for node in tree.body:
            if isinstance(node, ast.Assign) and isinstance(node.value, ast.Call) and getattr(node.value.func, "id", "") == "MetricBuffer":
                found.append(f"{path.name}:{node.lineno} module-level MetricBuffer")
    return found


def test_one_run_recorder_no_active_run_calls_and_no_global_buffer():
    paths = [*(SRC / "run").glob("*.py"), *(SRC / "agents").glob("*.py"), *(SRC / "tracking").glob("*.py"), SRC / "train.py"]
    assert not implicit_run_calls(paths), implicit_run_calls(paths)


def test_the_recorder_check_sees_an_implicit_call(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import mlflow\nBUF = MetricBuffer(None, 'r', True)\n"
                   "def f(p):\n    mlflow.log_artifact(p)\n    import_mlflow().set_tags({})\n    client.log_artifact('r', p)\n")
    assert implicit_run_calls([bad]) == ["bad.py:4 log_artifact", "bad.py:5 set_tags", "bad.py:2 module-level MetricBuffer"]


def test_every_run_file_name_is_spelled_once():
    """The names of run_files.py appear as string literals nowhere else in the package."""
    from prompted_explore.core import run_files

    names = {v for k, v in vars(run_files).items() if k.isupper() and isinstance(v, str)}
    spelled = [f"{p.relative_to(SRC)}:{n.lineno} {n.value!r}" for p in SRC.rglob("*.py") if p.name != "run_files.py"
               for n in ast.walk(ast.parse(p.read_text())) if isinstance(n, ast.Constant) and n.value in names]
    assert not spelled, spelled


def test_no_tracked_file_names_a_machine_path():
    """Nothing in the project names a machine path: scripts, configs, docs and results' commands are relative to the
    repository (a run record's paths are scrubbed on export, tracking/run_records.py)."""
    import re
    import subprocess

    root = SRC.parents[1]
    files = subprocess.run(["git", "ls-files"], cwd=root, capture_output=True, text=True, check=True).stdout.split()
    machine = re.compile(r"(?<![\w.<~])/(?:work|root|home|Users)/[A-Za-z0-9_.-]+")
    found = []
    for name in files:
        path = root / name
        if path.suffix in (".png", ".pdf", ".gz", ".zip", ".npy") or not path.is_file():
            continue
        try:
            text = path.read_text()
        except UnicodeDecodeError:
            continue
        found += [f"{name}: {m.group(0)}" for m in machine.finditer(text)][:1]
    assert not found, "\n".join(found[:20])
