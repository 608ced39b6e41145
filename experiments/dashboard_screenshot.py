"""Screenshot of the MLflow dashboard comparing one metric across a sweep's runs (``make screenshot``).

    python experiments/dashboard_screenshot.py --store outputs/mlflow.db [--parent RUN_ID | --filter "MLflow filter"]
        [--metric eval/success_rate] [--out docs/img/dashboard.png] [--runs-out docs/img/dashboard_runs.png]

Starts ``mlflow ui`` on 127.0.0.1 (a free port) over the given SQLite store, opens in headless Debian
chromium the comparison of ``--metric`` across the children of the sweep (``--parent``, default the
newest sweep parent whose children logged the metric), writes the PNG, and stops the UI, also on
failure. ``--runs-out`` also saves the runs table with the children unfolded under their parent and
the sweep's columns (method, seed, guidance.t_guide). ``--filter`` takes runs that are no sweep's children
(an MLflow search filter, e.g. ``"tags.seed = '0' and params.budget.name = 'paper'"``: the paper-scale runs of
one seed, one line per method). docs/dashboard.md says how the committed screenshot's store was made.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from prompted_explore.analysis import dashboard as ui
from prompted_explore.tracking.mlflow_store import import_mlflow
from prompted_explore.tracking.server import MlflowServer

ROOT = Path(__file__).resolve().parents[1]


def sweep_runs(uri: str, experiment: str, metric: str, parent: str | None) -> tuple[str, str, list[str]]:
    """(experiment id, parent run id, its children's run ids): the given parent, or the newest sweep
    parent whose children logged ``metric``."""
    client = import_mlflow().MlflowClient(tracking_uri=uri)
    exp = client.get_experiment_by_name(experiment)
    if exp is None:
        raise SystemExit(f"no experiment {experiment!r} in the store")
    parents = [parent] if parent else [r.info.run_id for r in client.search_runs(
        [exp.experiment_id], "tags.sweep = 'true'", order_by=["attributes.start_time DESC"])]
    for pid in parents:
        children = client.search_runs([exp.experiment_id], f"tags.mlflow.parentRunId = '{pid}'",
                                      order_by=["attributes.start_time ASC"])
        logged = [c.info.run_id for c in children if metric in c.data.metrics]
        if logged:
            return exp.experiment_id, pid, logged
    raise SystemExit(f"no sweep in the store whose runs logged {metric!r} (make sweep, or see docs/dashboard.md)")


def filtered_runs(uri: str, experiment: str, metric: str, where: str) -> tuple[str, list[str]]:
    """(experiment id, the FINISHED runs matching ``where`` that logged ``metric``), oldest first."""
    client = import_mlflow().MlflowClient(tracking_uri=uri)
    exp = client.get_experiment_by_name(experiment)
    if exp is None:
        raise SystemExit(f"no experiment {experiment!r} in the store")
    runs = client.search_runs([exp.experiment_id], f"{where} and attributes.status = 'FINISHED'",
                              order_by=["attributes.start_time ASC"])
    logged = [r.info.run_id for r in runs if metric in r.data.metrics]
    if not logged:
        raise SystemExit(f"no FINISHED run matches {where!r} and logged {metric!r}")
    return exp.experiment_id, logged


def shoot(uri: str, exp_id: str, parent: str | None, children: list[str], metric: str, out: Path,
          runs_out: Path | None) -> None:
    with ui.browser_page(width=1600, height=900) as page:
        if runs_out is not None and parent is not None:
            if ui.open_runs_table(page, uri, exp_id, parent) != "runs":
                raise SystemExit("the dashboard did not open on the runs table")
            page.locator(f"[role=row][row-id='{children[0]}']").first.wait_for()
            runs_out.parent.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(runs_out))
        drawn = ui.open_metric_comparison(page, uri, exp_id, children, metric)
        if len(drawn["vertices"]) != len(children):
            raise SystemExit(f"the chart shows {len(drawn['vertices'])} lines for {len(children)} runs: {drawn}")
        out.parent.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(out))
    print(f"{out}: {metric} of {len(children)} runs ({', '.join(drawn['legend'])})")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--store", type=Path, default=ROOT / "outputs" / "mlflow.db", help="the SQLite file of the store")
    ap.add_argument("--experiment", default="prompted-explore")
    ap.add_argument("--parent", default=None, help="the sweep's parent run id (default: the newest sweep)")
    ap.add_argument("--filter", default=None, help="instead of a sweep: the runs matching this MLflow search filter")
    ap.add_argument("--metric", default="eval/success_rate")
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "img" / "dashboard.png")
    ap.add_argument("--runs-out", type=Path, default=None, help="also save the runs table, children unfolded")
    args = ap.parse_args(argv)
    if not args.store.is_file():
        raise SystemExit(f"{args.store} is not a SQLite store (run a sweep first: make sweep)")
    with tempfile.TemporaryDirectory() as tmp, MlflowServer(f"sqlite:///{args.store.resolve()}", Path(tmp) / "ui.log",
                                                            command="ui") as server:
        if args.filter:
            (exp_id, children), parent = filtered_runs(server.uri, args.experiment, args.metric, args.filter), None
        else:
            exp_id, parent, children = sweep_runs(server.uri, args.experiment, args.metric, args.parent)
        shoot(server.uri, exp_id, parent, children, args.metric, args.out, args.runs_out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
