"""Compact run records: one JSON file per finished run, kept in git in place of an MLflow store.

Why: a store holds every training metric of every run (a paper-scale run is ~22,000 metric rows, ~6 MB of
SQLite); committed, the stores made the repository 273 MB and one session's submission too big to land. What the
tables and figures need of a run is far less: its identity (tags and params: config hash, commit, numeric
domain, llama build), its final metrics, its evaluation curve and its proposal statistics. A record keeps
exactly that, ~30–60 KB of text per paper-scale run, and reads back as the frame ``mlflow.search_runs`` gives
(``runs_frame``) and the histories ``MlflowClient.get_metric_history`` gives (``RecordHistory``), so every table
builder runs unchanged on records or on a store.

A record (``SCHEMA``)::

    {"schema": ..., "run_id", "run_name", "experiment", "status", "start_time", "end_time" (ms since epoch),
     "tags": {...}, "params": {...},
     "metrics": {key: last value}           # every metric's latest value, as search_runs reports it
     "history": {key: [[step, value], ...]}} # in MLflow's order, for the keys under HISTORY_PREFIXES

Machine paths in params and tags (a run's output folder, the store it logged to) are replaced by
``MACHINE_PATH`` (or by the part below the project, ``experiments/...``): they name the machine, not the run,
and a record in git names none. A run's config hash is computed without them (``core.run_identity``).
NaN metrics are written as JSON's ``NaN`` (Python's json reads them back).
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterable
from pathlib import Path

import pandas as pd

SCHEMA = "prompted-explore/run-record/1"
# the curves every table and figure reads (eval/*), the guide's own counters and the proposer's cost
HISTORY_PREFIXES = ("eval/", "perf/", "train/epsilon", "train/llm_actions", "train/policy_actions",
                    "train/llm_fallbacks", "train/proposals_valid_rate", "train/success_rate")
MACHINE_PATH = "<machine path>"
# an absolute path, bare or inside a URI (sqlite:////x, file:///x); the project-relative tail is kept
_PATH = re.compile(r"^(?:[a-z]+:/{2,3})?(/[^\s]*)$")
_PROJECT_PARTS = ("experiments/", "outputs/", "conf/")


class RecordError(ValueError):
    """A file that is not a run record of this schema (named, with what is wrong)."""


def scrub(value: str) -> str:
    """A machine path becomes its part below the project (``experiments/scenes``) or ``MACHINE_PATH``."""
    m = _PATH.match(str(value))
    if not m:
        return value
    path = m.group(1)
    for part in _PROJECT_PARTS:
        i = path.find("/" + part)
        if i >= 0:
            return path[i + 1:]
    return MACHINE_PATH


def record_of(client, run, history_prefixes: tuple[str, ...] = HISTORY_PREFIXES) -> dict:
    """The record of one MLflow run (``client``: an MlflowClient of its store)."""
    info, data = run.info, run.data
    history = {}
    for key in sorted(data.metrics):
        if key.startswith(history_prefixes):
            history[key] = [[int(m.step), float(m.value)] for m in client.get_metric_history(info.run_id, key)]
    exp = client.get_experiment(info.experiment_id)
    return {"schema": SCHEMA, "run_id": info.run_id, "run_name": info.run_name, "experiment": exp.name,
            "status": info.status, "start_time": info.start_time, "end_time": info.end_time,
            "tags": {k: scrub(v) for k, v in sorted(data.tags.items())},
            "params": {k: scrub(v) for k, v in sorted(data.params.items())},
            "metrics": {k: float(v) for k, v in sorted(data.metrics.items())}, "history": history}


def record_name(record: dict) -> str:
    """``<run name>__<run id>.json``: browsable by method and seed, unique by id."""
    name = re.sub(r"[^A-Za-z0-9_.-]+", "_", record.get("run_name") or "run")
    return f"{name}__{record['run_id']}.json"


def write_record(record: dict, folder: Path) -> Path:
    """One record as indented JSON (text: diffable, ~30–60 KB a paper-scale run)."""
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / record_name(record)
    body = {k: v for k, v in record.items() if k != "history"}
    text = json.dumps(body, indent=1, sort_keys=False)[:-2]  # the history on one line per key: compact, diffable
    hist = ",\n".join(f'  {json.dumps(k)}: {json.dumps(v, separators=(",", ":"))}' for k, v in record["history"].items())
    path.write_text(text + ',\n "history": {\n' + hist + "\n }\n}\n")
    return path


def read_record(path: Path) -> dict:
    try:
        record = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise RecordError(f"{path}: not a readable run record ({e})") from e
    if not isinstance(record, dict) or record.get("schema") != SCHEMA:
        raise RecordError(f"{path}: not a run record of schema {SCHEMA} (schema={record.get('schema') if isinstance(record, dict) else None!r})")
    missing = [k for k in ("run_id", "status", "start_time", "tags", "params", "metrics", "history") if k not in record]
    if missing:
        raise RecordError(f"{path}: run record lacks {', '.join(missing)}")
    return record


# wall-clock figures: they differ between any two runs, whatever the seed (tests/run_fingerprint.py leaves out the same)
WALL_CLOCK = ("perf/", "time/fps", "time/time_elapsed")


def record_differences(a: dict, b: dict, ignore: tuple[str, ...] = WALL_CLOCK) -> tuple[list[str], int]:
    """What two runs' records log differently, metric by metric (final values and histories, keys under
    ``ignore`` aside), and how many metrics were compared. Why: a check that two configurations are the same run
    in all but name (the guide_quality protocol's q = 1 mixture against the heuristic guide), made on the kept
    records rather than on two stores. NaN equals NaN here (a run's avg steps is NaN when nothing succeeds)."""
    def same(x, y) -> bool:
        return x == y or (x != x and y != y)

    out, compared = [], 0
    for part in ("metrics", "history"):
        keys = sorted(k for k in {*a[part], *b[part]} if not k.startswith(ignore))
        for key in keys:
            compared += 1
            x, y = a[part].get(key), b[part].get(key)
            if x is None or y is None:
                out.append(f"{part} {key}: only in {'the second' if x is None else 'the first'} record")
            elif part == "metrics" and not same(x, y):
                out.append(f"metrics {key}: {x!r} != {y!r}")
            elif part == "history" and (len(x) != len(y) or not all(s == t and same(u, v) for (s, u), (t, v) in zip(x, y))):
                first = next((i for i, (p, q) in enumerate(zip(x, y)) if p[0] != q[0] or not same(p[1], q[1])), min(len(x), len(y)))
                out.append(f"history {key}: differs from point {first} ({len(x)} and {len(y)} points)")
    return out, compared


def export_runs(tracking_uri: str, folder: Path, experiment: str = "prompted-explore",
                run_ids: Iterable[str] | None = None) -> list[Path]:
    """Write the records of a store's FINISHED runs (or of ``run_ids``) into ``folder``; sweep parents are skipped."""
    from prompted_explore.tracking.mlflow_store import check_reachable, import_mlflow

    check_reachable(tracking_uri)
    client = import_mlflow().MlflowClient(tracking_uri=tracking_uri)
    if run_ids is not None:
        runs = [client.get_run(r) for r in run_ids]
        unfinished = [f"{r.info.run_id} ({r.info.status})" for r in runs if r.info.status != "FINISHED"]
        if unfinished:
            raise RecordError(f"only finished runs are kept as records: {', '.join(unfinished)}")
    else:
        exp = client.get_experiment_by_name(experiment)
        if exp is None:
            raise SystemExit(f"no experiment {experiment!r} in {tracking_uri}")
        runs = client.search_runs([exp.experiment_id], "attributes.status = 'FINISHED'", max_results=50000)
    return [write_record(record_of(client, r), folder) for r in runs if r.data.tags.get("sweep") != "true"]


def runs_frame(records: list[dict], experiment: str = "prompted-explore", status: str = "FINISHED") -> pd.DataFrame:
    """The records as ``mlflow.search_runs`` frames its runs: run_id, experiment_id, status, artifact_uri,
    start/end time (UTC timestamps), ``metrics.*`` (NaN where absent), ``params.*`` and ``tags.*`` (None where
    absent); newest first, then by run id, as MLflow's SQL store orders them."""
    rows = [r for r in records if r.get("experiment", experiment) == experiment and r["status"] == status]
    rows.sort(key=lambda r: r["run_id"])
    rows.sort(key=lambda r: -(r["start_time"] or 0))
    info = {"run_id": [r["run_id"] for r in rows], "experiment_id": [r.get("experiment") for r in rows],
            "status": [r["status"] for r in rows], "artifact_uri": [None] * len(rows),
            "start_time": [pd.to_datetime(r["start_time"], unit="ms", utc=True) for r in rows],
            "end_time": [pd.to_datetime(r["end_time"], unit="ms", utc=True) for r in rows]}
    cols: dict[str, list] = {}
    for prefix, field, null in (("metrics.", "metrics", float("nan")), ("params.", "params", None), ("tags.", "tags", None)):
        keys = sorted({k for r in rows for k in r[field]})
        cols.update({prefix + k: [r[field].get(k, null) for r in rows] for k in keys})
    return pd.DataFrame({**info, **cols})


class RecordHistory:
    """``get_metric_history`` over records: the (step, value) points of one run's metric, in MLflow's order."""

    def __init__(self, records: list[dict]) -> None:
        self._by_id = {r["run_id"]: r for r in records}

    def __call__(self, run_id: str, key: str) -> list[tuple[int, float]]:
        record = self._by_id.get(run_id)
        if record is None:
            raise KeyError(f"no run record for run {run_id}")
        if key not in record["history"]:
            if key in record["metrics"]:
                raise RecordError(f"run {run_id}'s record keeps only the last value of {key} (HISTORY_PREFIXES)")
            return []
        return [(int(s), float(v)) for s, v in record["history"][key]]


def mlflow_history(tracking_uri: str):
    """The same callable over a store: (run_id, key) -> [(step, value), ...]."""
    from prompted_explore.tracking.mlflow_store import import_mlflow

    client = import_mlflow().MlflowClient(tracking_uri=tracking_uri)
    return lambda run_id, key: [(int(m.step), float(m.value)) for m in client.get_metric_history(run_id, key)]


def manifest_ids(path: Path) -> list[str]:
    """A manifest (``records.txt``): one run id per line, ``#`` starts a comment."""
    ids = [line.split("#", 1)[0].strip() for line in Path(path).read_text().splitlines()]
    return [i for i in ids if i]


def load_records(source: Path, pool: Path | None = None) -> list[dict]:
    """The records a source names: a folder of records, one record file, or a manifest whose run ids are looked
    up in ``pool`` (default: the ``records/`` folder beside the manifest's results folder). A manifest naming a
    run without a record is refused, naming the ids."""
    source = Path(source)
    if source.is_dir():
        return [read_record(p) for p in sorted(source.glob("*.json"))]
    if source.suffix == ".json":
        return [read_record(source)]
    if not source.is_file():
        raise FileNotFoundError(f"no run records at {source} (a folder of records, a record or a records.txt manifest)")
    pool = Path(pool) if pool is not None else default_pool(source)
    files = {p.name.rsplit("__", 1)[-1].removesuffix(".json"): p for p in pool.glob("*.json")}
    ids = manifest_ids(source)
    absent = [i for i in ids if i not in files]
    if absent:
        raise RecordError(f"{source}: {len(absent)} run(s) without a record in {pool}: {', '.join(absent[:5])}")
    return [read_record(files[i]) for i in ids]


def default_pool(manifest: Path) -> Path:
    """The shared record folder: ``experiments/results/records/`` above the manifest's folder."""
    for parent in Path(manifest).resolve().parents:
        if (parent / "records").is_dir() and parent.name == "results":
            return parent / "records"
    from prompted_explore.core.project import ROOT

    return ROOT / "experiments" / "results" / "records"


def is_record_source(source) -> bool:
    """A run source that is records (a folder, a record or a manifest on disk), not a store's URI."""
    text = str(source)
    return not re.match(r"^[a-z][a-z0-9+.-]*:", text) and Path(text).exists()


def source_frame(source, experiment: str = "prompted-explore") -> pd.DataFrame:
    """FINISHED runs of ``source`` (records, or a store's URI) as ``mlflow.search_runs`` frames them."""
    if is_record_source(source):
        return runs_frame(load_records(Path(source)), experiment)
    from prompted_explore.tracking.mlflow_store import check_reachable, import_mlflow

    check_reachable(source)
    mlflow = import_mlflow()
    mlflow.set_tracking_uri(source)
    return mlflow.search_runs(experiment_names=[experiment], filter_string="attributes.status = 'FINISHED'")


def source_history(source):
    """(run_id, key) -> [(step, value), ...] over ``source`` (records, or a store's URI)."""
    return RecordHistory(load_records(Path(source))) if is_record_source(source) else mlflow_history(source)


SOURCE_TAG = "record.run_id"  # an imported run's tag: the id of the run its record was exported from


def import_records(records: list[dict], tracking_uri: str, experiment: str = "prompted-explore") -> int:
    """Load records into a store as FINISHED runs (``make mlflow-ui RECORDS=...``: the dashboard over the committed
    runs): tags, params, every metric's last value and the kept curves (HISTORY_PREFIXES) at their steps, the
    original start and end times; tagged ``SOURCE_TAG``. A record already imported (by that tag), or whose run is in
    the store itself, is skipped, so a second call adds nothing. Returns how many runs were created."""
    from mlflow.entities import Metric, Param

    from prompted_explore.tracking.mlflow_store import import_mlflow

    client = import_mlflow().MlflowClient(tracking_uri=tracking_uri)
    exp = client.get_experiment_by_name(experiment)
    exp_id = exp.experiment_id if exp else client.create_experiment(experiment)
    stored = client.search_runs([exp_id], max_results=50000)  # a record's own run, or one imported from it, is there
    have = {r.data.tags.get(SOURCE_TAG) for r in stored} | {r.info.run_id for r in stored}
    created = 0
    for record in records:
        if record["run_id"] in have:
            continue
        tags = {**record["tags"], SOURCE_TAG: record["run_id"], "mlflow.runName": record.get("run_name") or ""}
        run = client.create_run(exp_id, start_time=record["start_time"], tags=tags, run_name=record.get("run_name"))
        stamp = record["end_time"] or record["start_time"]
        metrics = [Metric(k, float(v), stamp, int(step)) for k, points in record["history"].items() for step, v in points]
        metrics += [Metric(k, float(v), stamp, 0) for k, v in record["metrics"].items() if k not in record["history"]]
        params = [Param(k, str(v)) for k, v in record["params"].items()]
        for i in range(0, len(params), 100):  # MLflow's batch limits: 100 params, 1,000 metrics a call
            client.log_batch(run.info.run_id, params=params[i:i + 100])
        for i in range(0, len(metrics), 1000):
            client.log_batch(run.info.run_id, metrics=metrics[i:i + 1000])
        client.set_terminated(run.info.run_id, record["status"], end_time=record["end_time"])
        created += 1
    return created


def commit_records(paths: list[Path]) -> None:
    """One commit holding these records (and nothing else staged before): a finished run kept as it finishes."""
    import subprocess

    names = sorted(p.name.rsplit("__", 1)[0] for p in paths)
    message = f"run records: {len(paths)} run(s) ({', '.join(names[:4])}{', ...' if len(names) > 4 else ''})"
    files = [str(p) for p in paths]
    subprocess.run(["git", "add", "--", *files], check=True)
    done = subprocess.run(["git", "commit", "-m", message, "--", *files], capture_output=True, text=True)
    print(done.stdout.strip().splitlines()[0] if done.returncode == 0 else f"nothing committed: {done.stdout.strip() or done.stderr.strip()}")


def main(argv: list[str] | None = None) -> None:
    """``make record`` (export finished runs as records, then ``git add`` them) and ``make mlflow-ui RECORDS=...``
    (load records into a store for the dashboard)."""
    import argparse

    from prompted_explore.tracking.mlflow_store import configured_tracking_uri, masked_uri

    ap = argparse.ArgumentParser(description="Compact run records: export finished MLflow runs, or load records into a store.")
    sub = ap.add_subparsers(dest="cmd", required=True)
    ex = sub.add_parser("export", help="write the records of a store's finished runs")
    ex.add_argument("--tracking-uri", default=configured_tracking_uri(), help="the store to read (default: the project's)")
    ex.add_argument("--run-id", nargs="*", default=None, help="these runs (default: every FINISHED run of the experiment)")
    ex.add_argument("--out", type=Path, default=None, help="where the records go (default: experiments/results/records)")
    ex.add_argument("--commit", action="store_true", help="then git-commit the records written (make record)")
    cmp = sub.add_parser("compare", help="do two records log the same metrics, value for value (wall-clock aside)?")
    cmp.add_argument("first", type=Path)
    cmp.add_argument("second", type=Path)
    ld = sub.add_parser("load", help="load records (a folder, a record, a records.txt manifest) into a store")
    ld.add_argument("source", type=Path, nargs="+")
    ld.add_argument("--tracking-uri", required=True, help="the store to load into (a fresh one: sqlite:///outputs/records/mlflow.db)")
    for p in (ex, ld):
        p.add_argument("--experiment", default="prompted-explore")
    args = ap.parse_args(argv)
    if args.cmd == "export":
        out = args.out or default_pool(Path("."))
        paths = export_runs(args.tracking_uri, out, args.experiment, args.run_id or None)
        kb = sum(p.stat().st_size for p in paths) / 1024
        print(f"{len(paths)} run record(s) from {masked_uri(args.tracking_uri)} in {out} ({kb:,.0f} KB)")
        if args.commit and paths:
            commit_records(paths)
        return
    if args.cmd == "compare":
        diffs, compared = record_differences(read_record(args.first), read_record(args.second))
        print("\n".join(diffs) if diffs else f"equal: {compared} metrics and histories compared (wall-clock figures aside)")
        raise SystemExit(1 if diffs else 0)
    records = {r["run_id"]: r for source in args.source for r in load_records(source)}
    n = import_records(list(records.values()), args.tracking_uri, args.experiment)
    print(f"{n} run(s) loaded into {masked_uri(args.tracking_uri)} ({len(records) - n} were there already)")


if __name__ == "__main__":
    main()
