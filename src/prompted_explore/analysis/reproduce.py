"""``make reproduce-table``: run the Table I runs that are missing, then build the table.

    python -m prompted_explore.analysis.reproduce --profile paper|quick [--seeds 0 1] [--dry-run] [--out DIR]

A run is identified by its resolved config (the ``config_hash`` tag, see ``train.config_hash``):
only (method, seed) pairs without a FINISHED run of the same hash are launched, as one Hydra
joblib multirun per method, so a second invocation launches nothing. Then Table I is written with
a per-run summary CSV exported from MLflow and a metadata file (command, commit, wall time, seeds).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

from prompted_explore.analysis.table import TABLE_I, load_runs, table_one, to_markdown, write_table

ROOT = Path(__file__).resolve().parents[3]
PROFILES = {
    "paper": {"budget": "paper", "seeds": [0, 1, 2, 3, 4], "methods": list(TABLE_I), "extra": []},
    "quick": {"budget": "quick", "seeds": [0], "methods": list(TABLE_I), "extra": []},
}


def planned_hashes(profile: dict, extra: list[str]) -> dict[tuple[str, int], str]:
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    from prompted_explore.config_schema import register
    from prompted_explore.train import config_hash

    register()
    GlobalHydra.instance().clear()
    out = {}
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        for method in profile["methods"]:
            for seed in profile["seeds"]:
                cfg = compose("train", overrides=[f"experiment={method}", f"seed={seed}", f"budget={profile['budget']}", *extra])
                out[(method, seed)] = config_hash(cfg)
    GlobalHydra.instance().clear()
    return out


def missing_runs(tracking_uri: str, experiment: str, planned: dict) -> list[tuple[str, int]]:
    runs = load_runs(tracking_uri, experiment)
    have = set(runs["tags.config_hash"].dropna()) if "tags.config_hash" in runs else set()
    return [key for key, h in planned.items() if h not in have]


def launch(missing: list[tuple[str, int]], profile: dict, extra: list[str], tracking_uri: str, n_jobs: int) -> None:
    by_method: dict[str, list[int]] = {}
    for method, seed in missing:
        by_method.setdefault(method, []).append(seed)
    for method, seeds in by_method.items():
        cmd = [sys.executable, "-m", "prompted_explore.train", "-m", f"experiment={method}",
               f"seed={','.join(map(str, seeds))}", f"budget={profile['budget']}", "hydra/launcher=joblib",
               f"hydra.launcher.n_jobs={n_jobs}", f"logger.tracking_uri={tracking_uri}", "logger.progress_bar=false", *extra]
        print("launching:", " ".join(cmd[2:]), flush=True)
        subprocess.run(cmd, cwd=ROOT, check=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", choices=sorted(PROFILES), default="paper")
    ap.add_argument("--tracking-uri", default=f"sqlite:///{ROOT}/outputs/mlflow.db")
    ap.add_argument("--experiment", default="prompted-explore")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--n-jobs", type=int, default=2)
    ap.add_argument("--seeds", type=int, nargs="+", default=None,
                    help="run only these of the profile's seeds (a long reproduction can be continued later)")
    ap.add_argument("--dry-run", action="store_true", help="list the missing runs, launch nothing")
    ap.add_argument("overrides", nargs="*", help="extra Hydra overrides applied to every run (part of its identity)")
    args = ap.parse_args(argv)
    profile = dict(PROFILES[args.profile])
    if args.seeds is not None:
        profile["seeds"] = sorted(set(args.seeds))
    from prompted_explore.tracking.mlflow_store import prepare_store

    prepare_store(args.tracking_uri, args.experiment)
    planned = planned_hashes(profile, args.overrides)
    missing = missing_runs(args.tracking_uri, args.experiment, planned)
    print(json.dumps({"planned": len(planned), "missing": [list(m) for m in missing]}), flush=True)
    if args.dry_run:
        return 0
    t0 = time.time()
    if missing:
        launch(missing, profile, args.overrides, args.tracking_uri, args.n_jobs)
    out = args.out or ROOT / "experiments" / "results" / args.profile
    runs = load_runs(args.tracking_uri, args.experiment)
    if "tags.config_hash" in runs:
        runs = runs[runs["tags.config_hash"].isin(set(planned.values()))]
    t = table_one(runs)
    write_table(t, out)
    keep = [c for c in runs.columns if c.startswith(("tags.method", "tags.seed", "tags.config_hash", "metrics.final/", "run_id"))]
    runs[keep].to_csv(out / "runs.csv", index=False)
    commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    (out / "meta.json").write_text(json.dumps({
        "command": "python -m prompted_explore.analysis.reproduce " + " ".join(argv if argv is not None else sys.argv[1:]),
        "commit": commit, "profile": args.profile, "seeds": profile["seeds"], "launched": [list(m) for m in missing],
        "wall_time_s": round(time.time() - t0, 1)}, indent=1))
    print(to_markdown(t))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
