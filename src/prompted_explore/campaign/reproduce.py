"""``make reproduce-table``: run the runs that are missing, then build Table I, the figures and the
ablation table from MLflow.

    python -m prompted_explore.campaign.reproduce --profile paper|quick [--seeds 0 1] [--parts table ablation window]
                                   [--guides llm_sac_shaping ...] [--dry-run | --build-only] [--out DIR] [extra Hydra overrides]

Parts: ``table`` (the Table I methods of conf/sweep/method_seeds.yaml), ``ablation`` (heuristic / random
proposers, sparse reward), ``window`` (each guide of ``grids.WINDOW_GUIDES`` — the LLM and its heuristic
candidates without it — at the T_guide values of conf/sweep/t_guide_seeds.yaml; T_guide = 0 is the
SAC + shaping run; ``--guides`` picks some, e.g. the LLM on fewer seeds in a second invocation). A run is identified by its resolved config (the ``config_hash`` tag, see
``run_identity.config_hash``): only runs without a FINISHED run of the same hash are launched, as one Hydra
joblib multirun per set of overrides (methods x seeds, ``--n-jobs`` at a time), so a second
invocation launches nothing. Runs live in ``--runs-dir``/<budget>/<overrides> and are launched with
``resume=auto``: a reproduction killed midway continues each unfinished run from its last checkpoint. A run that
asked the embedded LLM counts only if it ran on this install's llama.cpp build (``llm_build``; ``--llm-build any``
counts every run); runs of every numeric domain count unless ``--numeric-domain current`` (``numeric_domain``;
summary.md says which rows mix domains). Written to
``--out``: table1.{md,csv,tex}, time_to_success.{png,pdf}, guidance_window.{png,pdf} with
window.{md,csv}, ablation.{md,csv,tex}, runs.csv (per-run summary exported from MLflow), summary.md
and meta.json (command, commit, wall time, seeds, what was launched).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from prompted_explore.analysis.ablation import ABLATION, ablation_table, write_ablation
from prompted_explore.analysis.curves import (
    area_under_curve,
    plot_guidance_window,
    plot_time_to_success,
    success_curves,
    sustained_steps_to_threshold,
    window_markdown,
    window_summary,
)
from prompted_explore.analysis.grasp_bias import grasp_bias_table, write_grasp_bias
from prompted_explore.analysis.grasp_bias import to_markdown as grasp_bias_md
from prompted_explore.analysis.seed_spread import spread_table
from prompted_explore.analysis.seed_spread import to_markdown as spread_markdown
from prompted_explore.analysis.table import (
    REFERENCE_POLICIES,
    TABLE_I,
    at_default_window,
    load_runs,
    reference_runs,
    table_one,
    to_markdown,
    write_table,
)
from prompted_explore.analysis.window_claims import tests_markdown, window_tests
from prompted_explore.campaign.grids import (
    WINDOW_GUIDES,
    guide_quality_grid,
    paper_seeds,
    table_methods,
    window_t_guides,
)
from prompted_explore.campaign.llm_build import CHOICES as LLM_BUILDS
from prompted_explore.campaign.llm_build import counted_runs
from prompted_explore.campaign.numeric_domain import CHOICES as NUMERIC_DOMAINS
from prompted_explore.campaign.numeric_domain import counted_runs as counted_in_domain
from prompted_explore.campaign.numeric_domain import domain_counts, domains_markdown, run_domains
from prompted_explore.core.project import ROOT
from prompted_explore.core.run_environment import write_meta
from prompted_explore.run.config_compose import compose_train
from prompted_explore.tracking.mlflow_store import configured_tracking_uri, masked_uri

REFERENCE_RUNS = ROOT / "experiments" / "results" / "reference_policies" / "reference_runs.csv"
PARTS = ("table", "ablation", "window", "guide_quality")
GUIDE_QUALITY = guide_quality_grid()
PROFILES = {  # the paper profile's grid is the sweep files' (experiments.grids); quick is one seed, one window
    "paper": {"budget": "paper", "seeds": paper_seeds(), "t_guide": window_t_guides("paper"), "guides": list(WINDOW_GUIDES),
              "quality_seeds": GUIDE_QUALITY["seeds"]},
    "quick": {"budget": "quick", "seeds": [0], "t_guide": [1000], "guides": list(WINDOW_GUIDES),
              "quality_seeds": GUIDE_QUALITY["seeds"][:1]},
}
THRESHOLDS = (0.5, 0.7, 0.9)  # the steps-to-success columns runs.csv always carries
Job = tuple[str, int, tuple[str, ...]]  # (method, seed, extra overrides)


def planned_jobs(profile: dict, parts: list[str]) -> dict[str, list[Job]]:
    """The runs each part needs (parts share runs: the default llm_sac_shaping is in all three)."""
    seeds = profile["seeds"]
    jobs: dict[str, list[Job]] = {}
    if "table" in parts:
        jobs["table"] = [(m, s, ()) for m in profile.get("methods", table_methods()) for s in seeds]
    if "ablation" in parts:
        jobs["ablation"] = [(m, s, ()) for m in ABLATION for s in seeds]
    if "window" in parts:
        guides = profile["guides"]
        jobs["window"] = [(m, s, ()) for m in ("sac_shaping", *guides) for s in seeds] + [
            (g, s, (f"guidance.t_guide={t}",)) for g in guides for t in profile["t_guide"] for s in seeds]
    if "guide_quality" in parts:  # its own fresh seeds and evaluation set: the unguided pairs first, then the guide
        fixed, qs = GUIDE_QUALITY["fixed"], GUIDE_QUALITY["q"]
        jobs["guide_quality"] = [("sac_shaping", s, fixed) for s in profile["quality_seeds"]] + [
            (GUIDE_QUALITY["guide"], s, (*fixed, f"proposer.q={q}")) for s in profile["quality_seeds"] for q in qs]
    return jobs


def planned_hashes(profile: dict, jobs: list[Job], extra: list[str]) -> dict[Job, str]:
    from prompted_explore.core.run_identity import config_hash

    return {job: config_hash(compose_train([f"experiment={job[0]}", f"seed={job[1]}", f"budget={profile['budget']}",
                                            *job[2], *extra])) for job in dict.fromkeys(jobs)}


def jobs_guides(window_jobs: list[Job]) -> list[str]:
    """The guides a window part covers, in WINDOW_GUIDES order."""
    return [g for g in WINDOW_GUIDES if any(m == g for m, _, _ in window_jobs)]


def stored_runs(tracking_uri: str, experiment: str, llm_build: str = "current", numeric: str = "any") -> pd.DataFrame:
    """The store's FINISHED runs that count for this install (``llm_build.counted_runs``: an embedded-LLM run of
    another llama build is neither done nor shown; with ``numeric`` current, ``numeric_domain.counted_runs``: a run
    of another numeric domain neither)."""
    runs, other = counted_runs(load_runs(tracking_uri, experiment), llm_build)
    if other:
        print(f"{other} embedded-LLM run(s) of another llama.cpp build are not counted (tags runtime.llama_cpu_features, "
              "runtime.version.llama-cpp-python; --llm-build any counts them)", flush=True)
    runs, elsewhere = counted_in_domain(runs, numeric)
    if elsewhere:
        print(f"{elsewhere} run(s) of another numeric domain are not counted (tag runtime.numeric_domain; "
              "--numeric-domain any counts them)", flush=True)
    return runs


def missing_runs(tracking_uri: str, experiment: str, planned: dict[Job, str], llm_build: str = "current",
                 numeric: str = "any") -> list[Job]:
    runs = stored_runs(tracking_uri, experiment, llm_build, numeric)
    have = set(runs["tags.config_hash"].dropna()) if "tags.config_hash" in runs else set()
    return [job for job, h in planned.items() if h not in have]


# The gate's SAC phase asks the LLM exactly what llm_sac_shaping of the same seed asks (same seed, env,
# proposer and schedule; checked on the paper profile's seed 0: 2,519 of 2,519 prompts and answers
# identical), so it is launched after it and its window is served from the shared proposal cache
# (paths.proposal_cache). Hydra's sweeper varies the first override slowest: experiment order is run order.
LAUNCH_AFTER = {"llm_sac_ppo_gate": "llm_sac_shaping"}


def launch_order(methods: list[str]) -> list[str]:
    """Methods in run order: a method after the one whose LLM answers it reuses, otherwise as given."""
    return sorted(methods, key=lambda m: LAUNCH_AFTER.get(m) in methods)


# override keys whose value is in the run's name (conf/experiment/mixture_sac_shaping.yaml: run_name), so runs that
# differ only in them share one multirun and one folder, whatever subset of their values is still missing
NAMED_KEYS = ("proposer.q",)


def launch_groups(missing: list[Job]) -> list[tuple[list[str], tuple[int, ...], tuple[str, ...], str]]:
    """The multiruns that launch ``missing``: (methods, seeds, overrides, folder name). Methods missing the same
    seeds under the same overrides share one; overrides that differ only in a NAMED_KEYS value are swept together
    (``proposer.q=0,0.5``), the seed varying slowest, so the two lanes stay busy across qualities."""
    seeds_of: dict[tuple[tuple[str, ...], str], list[int]] = {}
    for method, seed, over in missing:
        seeds_of.setdefault((over, method), []).append(seed)
    groups: dict[tuple[tuple[str, ...], tuple[int, ...]], list[str]] = {}
    for (over, method), seeds in seeds_of.items():
        groups.setdefault((over, tuple(sorted(seeds))), []).append(method)
    swept: dict[tuple, list[str]] = {}  # (methods, seeds, overrides without the named keys) -> named overrides
    for (over, seeds), methods in groups.items():
        plain = tuple(o for o in over if o.split("=", 1)[0] not in NAMED_KEYS)
        named = swept.setdefault((tuple(methods), seeds, plain), [])
        named.extend(o for o in over if o.split("=", 1)[0] in NAMED_KEYS and o not in named)
    out = []
    for (methods, seeds, plain), named in swept.items():
        values: dict[str, list[str]] = {}
        for o in named:
            key, value = o.split("=", 1)
            values.setdefault(key, []).append(value)
        over = (*plain, *(f"{k}={','.join(v)}" for k, v in values.items()))
        folder = "_".join([*(o.replace("=", "-") for o in plain), *values]) or "default"
        out.append((list(methods), seeds, over, folder))
    return out


def launch(missing: list[Job], profile: dict, extra: list[str], tracking_uri: str, n_jobs: int,
           runs_dir: Path = ROOT / "outputs" / "reproduce", launcher: str = "joblib") -> None:
    """One Hydra multirun per group of ``launch_groups``: methods x seeds (x named overrides) run side by side,
    ``n_jobs`` at a time; ``launcher``: any Hydra launcher the project configures (joblib, basic, submitit_local,
    ray, submitit_slurm: docs/cluster.md)."""
    for methods, seeds, over, folder in launch_groups(missing):
        # a stable directory per profile and override set, and resume=auto: a reproduction killed midway
        # continues each unfinished run from its last checkpoint when launched again
        sweep_dir = Path(runs_dir) / profile["budget"] / folder
        cmd = [sys.executable, "-m", "prompted_explore.train", "-m", f"experiment={','.join(launch_order(methods))}",
               f"seed={','.join(map(str, seeds))}", f"budget={profile['budget']}", *over, f"hydra/launcher={launcher}",
               *([f"hydra.launcher.n_jobs={n_jobs}"] if launcher == "joblib" else []),
               f"logger.tracking_uri={tracking_uri}", "logger.progress_bar=false",
               f"hydra.sweep.dir={sweep_dir}", "resume=auto", *extra]
        print("launching:", masked_uri(" ".join(cmd[2:])), flush=True)
        subprocess.run(cmd, cwd=ROOT, check=True)


def record_seconds(pool: Path | None = None) -> dict[tuple[str, str], float]:
    """(method, budget) -> the median wall time of that method's committed runs (run records: end - start), the
    figures an estimate can rest on. They ran two side by side on a 2-core machine, as ``make reproduce-table`` does."""
    from prompted_explore.tracking.run_records import default_pool, read_record

    pool = pool or default_pool(ROOT / "experiments" / "results" / "records.txt")
    times: dict[tuple[str, str], list[float]] = {}
    for path in sorted(Path(pool).glob("*.json")):
        r = read_record(path)
        key = (r["tags"].get("method"), r["params"].get("budget.name"))
        if r["end_time"] and r["start_time"] and r["params"].get("guidance.t_guide") in (None, "5000", "0"):
            times.setdefault(key, []).append((r["end_time"] - r["start_time"]) / 1000)
    return {k: float(pd.Series(v).median()) for k, v in times.items()}


def estimate_wall_time(missing: list[Job], budget: str, n_jobs: int, seconds: dict[tuple[str, str], float]) -> str:
    """What the user waits for: the missing runs' median times from the records, longest first on ``n_jobs`` lanes."""
    known = sorted((seconds[(m, budget)] for m, _, _ in missing if (m, budget) in seconds), reverse=True)
    unknown = sum((m, budget) not in seconds for m, _, _ in missing)
    lanes = [0.0] * max(1, n_jobs)
    for t in known:
        lanes[lanes.index(min(lanes))] += t
    text = f"estimated wall time: {max(lanes) / 3600:.1f} h for {len(known)} run(s) on {len(lanes)} lane(s)"
    text += " (median run times of the committed records, 2-core machine)"
    return text + (f"; {unknown} run(s) without a recorded time not counted" if unknown else "")


def _reference_lines(references: pd.DataFrame | None) -> dict[str, float]:
    """The policies that do not learn (heuristic, random): label -> mean final success, Fig. 3's horizontal lines."""
    if references is None or "tags.method" not in references:
        return {}
    lines = {}
    for method, label in REFERENCE_POLICIES.items():
        rows = references[references["tags.method"] == method]
        if len(rows):
            lines[label] = float(rows["metrics.final/success_rate"].mean())
    return lines


def gate_fork_steps(runs: pd.DataFrame) -> dict[str, float]:
    """Where the PPO gate's run leaves the SAC phase it shares with llm_sac_shaping (its fork), from its params."""
    gate = runs[runs["tags.method"] == "llm_sac_ppo_gate"] if "tags.method" in runs else runs.iloc[0:0]
    cols = ("params.gate.low_level_fraction", "params.budget.total_steps")
    if gate.empty or not all(c in gate for c in cols):
        return {}
    fork = pd.to_numeric(gate[cols[0]]) * pd.to_numeric(gate[cols[1]])
    return {"llm_sac_ppo_gate": float(fork.min())}


def build_outputs(tracking_uri: str, experiment: str, jobs: dict[str, list[Job]], planned: dict[Job, str],
                  out: Path, title: str, references: pd.DataFrame | None = None, llm_build: str = "current",
                  numeric: str = "any") -> dict:
    """Everything from MLflow: per part, the FINISHED runs of its planned hashes (of this install's llama build,
    unless ``llm_build`` is any); ``references`` (the reference policies' rows, table.reference_runs) join Table I
    and Fig. 3; summary.md and runs.csv say which numeric domain each run comes from."""
    runs = stored_runs(tracking_uri, experiment, llm_build, numeric)
    if "tags.config_hash" not in runs:
        runs = pd.DataFrame(columns=["run_id", "tags.method", "tags.config_hash", "metrics.final/success_rate"])
    runs = runs.drop_duplicates("tags.config_hash", keep="first")  # newest first: one run per config

    def part(name: str) -> pd.DataFrame:
        hashes = {planned[j] for j in jobs.get(name, [])}
        return runs[runs["tags.config_hash"].isin(hashes)]

    every = runs[runs["tags.config_hash"].isin(set(planned.values()))]
    curves = success_curves(tracking_uri, every) if len(every) else pd.DataFrame(
        columns=["run_id", "method", "seed", "t_guide", "step", "value"])
    out.mkdir(parents=True, exist_ok=True)
    written: dict = {}
    sections = [f"# {title}", ""]
    if "table" in jobs:
        refs = references if references is not None else pd.DataFrame(columns=["tags.method"])
        t = table_one(pd.concat([part("table"), refs], ignore_index=True), {**TABLE_I, **REFERENCE_POLICIES})
        written["table"] = write_table(t, out)
        tab_curves = curves[curves["run_id"].isin(part("table")["run_id"])]
        written["time_to_success"] = plot_time_to_success(tab_curves, out, title=f"Time to success ({title})",
                                                          starts=gate_fork_steps(part("table")),
                                                          references=_reference_lines(references))
        sections += ["## Table I", "", to_markdown(t), "", "![time to success](time_to_success.png)", ""]
    if "ablation" in jobs:
        from prompted_explore.analysis.ablation import to_markdown as ablation_md

        a = ablation_table(part("ablation"), curves)
        written["ablation"] = write_ablation(a, out)
        guides = {m: f"{m} ({ABLATION[m][0]} guide)" for m in ("llm_sac_shaping", "geometry_sac_shaping",
                                                               "heuristic_sac_shaping", "random_sac_shaping",
                                                               "sac_shaping")}
        abl_curves = curves[curves["run_id"].isin(part("ablation")["run_id"])]
        written["time_to_success_guides"] = plot_time_to_success(
            abl_curves, out, methods=guides, title=f"Which guide? ({title})", stem="time_to_success_guides",
            references=_reference_lines(references))
        sections += ["## Proposer and shaping ablation", "", ablation_md(a), "",
                     "![which guide](time_to_success_guides.png)", ""]
    if "window" in jobs:
        w = window_summary(part("window"), curves, guides=tuple(jobs_guides(jobs["window"])))
        w.to_csv(out / "guidance_window.csv", index=False)
        (out / "guidance_window.md").write_text(window_markdown(w) + "\n")
        written["window"] = plot_guidance_window(w, out, title=f"Guidance window ({title}; T_guide = 0: no guide)")
        tests = write_window_tests(runs_table(part("window"), curves), jobs["window"], out)
        sections += ["## Guidance window", "", window_markdown(w), "",
                     "![guidance window](guidance_window.png)", "", tests, ""]
    if "guide_quality" in jobs:
        sections += ["## How good must a guide be? (issue 46)", "", write_quality_part(part("guide_quality"), curves,
                                                                                    jobs["guide_quality"], out), ""]
    if len(every):  # the grasp-bias diagnosis over every method present (sparse rows come with the ablation)
        g = grasp_bias_at_default_window(every)
        written["grasp_bias"] = write_grasp_bias(g, out)
        sections += ["## Grasp bias: push share and success per occlusion level (final evaluation)", "",
                     grasp_bias_md(g), "", "## Seed spread (the paper's lower-variance claim)", "",
                     write_seed_spread(every, out), "", "## Numeric domains", "", domains_markdown(domain_counts(every)), ""]
    (out / "summary.md").write_text("\n".join(sections) + "\n")
    runs_table(every, curves).to_csv(out / "runs.csv", index=False)
    return written


def write_quality_part(runs: pd.DataFrame, curves: pd.DataFrame, quality_jobs: list[Job], out: Path) -> str:
    """The guide-quality curve, its registered tests and the guides placed on it (analysis.guide_quality)."""
    from prompted_explore.analysis.guide_quality import write_guide_quality

    if runs.empty:
        return "No run of this part has finished yet."
    budget = float(pd.to_numeric(runs["params.budget.total_steps"]).max())
    return write_guide_quality(runs_table(runs, curves), out, budget, len({s for _, s, _ in quality_jobs}))


def runs_table(every: pd.DataFrame, curves: pd.DataFrame) -> pd.DataFrame:
    """runs.csv: per counted run its identity, final metrics, steps to each threshold (empty where never reached),
    the curve columns and its numeric domain. Columns in a fixed order (identity first, then the metrics by name):
    MLflow returns them in an order that varies between builds of the same store, which made rebuilds diff."""
    identity = ["run_id", "start_time", "end_time", "tags.method", "tags.seed", "tags.config_hash",
                "params.guidance.t_guide"]
    metrics = sorted(c for c in every.columns if c.startswith(("metrics.final/", "metrics.time_to_success/")))
    if "params.proposer.q" in every and every["params.proposer.q"].notna().any():  # the mixture's quality
        identity.append("params.proposer.q")
    keep = [c for c in identity if c in every.columns] + metrics
    table = every[keep].assign(numeric_domain=run_domains(every))
    for thr in THRESHOLDS:
        col = f"metrics.time_to_success/{thr:g}"
        if col not in table:
            table[col] = float("nan")
    return table.merge(curve_columns(curves), on="run_id", how="left")


def grasp_bias_at_default_window(every: pd.DataFrame) -> pd.DataFrame:
    """The grasp-bias table over the runs at their budget's window: one run per seed (with the window part built
    too, pooling every T_guide of a method would mix five configurations into one row)."""
    return grasp_bias_table(at_default_window(every))


def write_seed_spread(every: pd.DataFrame, out: Path) -> str:
    """seed_spread.{md,csv}: every method's seed spread against SAC + shaping (analysis.seed_spread)."""
    df = spread_table(at_default_window(every), list(dict.fromkeys([*TABLE_I, *ABLATION])))  # one run per seed
    df.to_csv(out / "seed_spread.csv", index=False)
    md = spread_markdown(df)
    (out / "seed_spread.md").write_text(md + "\n")
    return md


def write_window_tests(runs: pd.DataFrame, window_jobs: list[Job], out: Path) -> str:
    """window_tests.{md,csv}: the paper's window claim tested per guide (analysis.window_claims), an answer from
    fewer seeds than the part plans marked interim; returns the md."""
    planned = {g: len({s for m, s, extra in window_jobs if m == g and extra}) for g in jobs_guides(window_jobs)}
    df, answers = window_tests(runs, list(planned), planned=planned)
    df.to_csv(out / "window_tests.csv", index=False)
    md = tests_markdown(df, answers)
    (out / "window_tests.md").write_text(md + "\n")
    return md


def curve_columns(curves: pd.DataFrame) -> pd.DataFrame:
    """Per run, from its evaluation curve: the sustained steps to each threshold (analysis.curves) and the
    area under the curve, as ``curve/sustained_steps_to/<thr>`` and ``curve/auc``."""
    cols = pd.DataFrame({"run_id": curves["run_id"].unique()})
    for thr in THRESHOLDS:
        s = sustained_steps_to_threshold(curves, thr)[["run_id", "steps"]]
        cols = cols.merge(s.rename(columns={"steps": f"curve/sustained_steps_to/{thr:g}"}), on="run_id", how="left")
    return cols.merge(area_under_curve(curves)[["run_id", "auc"]].rename(columns={"auc": "curve/auc"}), on="run_id",
                      how="left")


def references_for(option: str, profile: dict, overrides: list[str]) -> pd.DataFrame | None:
    """The reference rows a reproduction shows: ``auto`` takes the committed file where it measured the same
    final evaluation (paper budget, tuned evaluation set), a path takes that file, ``none`` nothing."""
    if option == "none":
        return None
    if option == "auto":
        tuned = not any(o.startswith("eval_set=") and o != "eval_set=tuned" for o in overrides)
        if profile["budget"] != "paper" or not tuned or not REFERENCE_RUNS.exists():
            return None
        option = str(REFERENCE_RUNS)
    return reference_runs(Path(option), profile["budget"], profile["seeds"])


def record_runs(tracking_uri: str, experiment: str, planned: dict[Job, str], out: Path, llm_build: str,
                numeric: str, pool: Path | None = None) -> Path:
    """Keep the counted planned runs as run records (``tracking.run_records``: into ``pool``, default
    experiments/results/records/) and name them in ``out``/records.txt, the manifest ``make tables`` reads."""
    from prompted_explore.tracking.run_records import SOURCE_TAG, default_pool, export_runs

    runs = stored_runs(tracking_uri, experiment, llm_build, numeric).drop_duplicates("tags.config_hash", keep="first")
    runs = runs[runs["tags.config_hash"].isin(set(planned.values()))] if "tags.config_hash" in runs else runs.iloc[0:0]
    source = runs[f"tags.{SOURCE_TAG}"] if f"tags.{SOURCE_TAG}" in runs else pd.Series(None, index=runs.index)
    kept = source.notna()  # loaded from a record (continue_from_records): the record exists, under its own id
    pool = pool or default_pool(out / "records.txt")
    export_runs(tracking_uri, pool, experiment, list(runs.loc[~kept, "run_id"]))
    ids = source.where(kept, runs["run_id"])
    lines = [f"{i}  # {r['tags.method']}  seed {r['tags.seed']}" for i, (_, r) in zip(ids, runs.iterrows())]
    (out / "records.txt").write_text("# the runs behind this folder's tables; their records in the records/ pool\n"
                                     + "".join(line + "\n" for line in sorted(lines)))
    print(f"{len(lines)} run record(s) in {pool}; manifest {out / 'records.txt'} (git add both)", flush=True)
    return out / "records.txt"


def continue_from_records(manifest: Path, tracking_uri: str, experiment: str) -> int:
    """Load the runs a results folder already keeps (its records.txt) into the store, so they count as done: a
    campaign continued on a fresh clone, whose store is empty, launches only the runs not yet kept. Returns how
    many were loaded (a record already in the store, or its own run, is skipped)."""
    from prompted_explore.tracking.run_records import import_records, load_records

    if not manifest.is_file():
        return 0
    loaded = import_records(load_records(manifest), tracking_uri, experiment)
    if loaded:
        print(f"{loaded} kept run(s) of {manifest} loaded into the store: they count as done", flush=True)
    return loaded


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", choices=sorted(PROFILES), default="paper")
    ap.add_argument("--parts", nargs="+", choices=PARTS, default=list(PARTS))
    ap.add_argument("--guides", nargs="+", choices=WINDOW_GUIDES, default=None,
                    help="the window part for these guides only (e.g. the LLM on fewer seeds, in its own invocation)")
    ap.add_argument("--seeds", type=int, nargs="+", default=None,
                    help="run only these of the profile's seeds (a long reproduction can be continued later)")
    ap.add_argument("--tracking-uri", default=configured_tracking_uri(),
                    help="a SQLite store or a tracking server, http://host:port (default: logger.tracking_uri of "
                         "conf/logger/mlflow.yaml)")
    ap.add_argument("--records", type=Path, default=None,
                    help="build from committed run records instead of a store (a records.txt manifest or a folder of "
                         "records, tracking.run_records); implies --build-only")
    ap.add_argument("--experiment", default="prompted-explore")
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--n-jobs", type=int, default=2)
    ap.add_argument("--runs-dir", type=Path, default=ROOT / "outputs" / "reproduce",
                    help="the runs' output folders (stable: a second invocation resumes unfinished runs there)")
    ap.add_argument("--dry-run", action="store_true", help="list the missing runs, launch nothing")
    ap.add_argument("--build-only", action="store_true",
                    help="launch nothing: build the tables and figures from the runs the store already has")
    ap.add_argument("--reference-runs", default="auto",
                    help="the reference policies' reference_runs.csv for Table I and Fig. 3; auto: the committed one "
                         "for the paper profile on the tuned evaluation set; none: leave them out")
    ap.add_argument("--llm-build", choices=LLM_BUILDS, default="current",
                    help="current: an embedded-LLM run counts only if it ran on this install's llama.cpp build (others "
                         "are relaunched and left out of the tables); any: count every run (a store made with another "
                         "install on purpose)")
    ap.add_argument("--numeric-domain", choices=NUMERIC_DOMAINS, default="any",
                    help="any: count runs of every numeric domain (summary.md says which row mixes them); current: "
                         "only runs of this machine's domain (cpu_pin.numeric_domain; the others are relaunched)")
    ap.add_argument("--launcher", default="joblib", help="the runs' Hydra launcher: joblib (--n-jobs at a time), basic, "
                    "submitit_local, ray, submitit_slurm (docs/cluster.md)")
    ap.add_argument("--record", action="store_true", help="then keep the counted runs as run records (experiments/"
                    "results/records/) and name them in --out/records.txt: a campaign's results, ready to commit")
    ap.add_argument("overrides", nargs="*", help="extra Hydra overrides applied to every run (part of its identity)")
    args = ap.parse_args(argv)
    profile = dict(PROFILES[args.profile])
    if args.seeds is not None:  # the guide-quality part has seeds of its own: --seeds picks among them there
        profile["seeds"] = sorted(set(args.seeds))
        profile["quality_seeds"] = [s for s in profile["quality_seeds"] if s in args.seeds] or profile["seeds"]
    if args.guides is not None:
        profile["guides"] = list(args.guides)
    if args.records is not None:  # committed run records: read-only, nothing is launched into them
        args.tracking_uri, args.build_only = str(args.records), True
    else:
        from prompted_explore.tracking.mlflow_store import prepare_store

        prepare_store(args.tracking_uri, args.experiment)
    out = args.out or ROOT / "experiments" / "results" / args.profile
    if args.records is None:
        continue_from_records(out / "records.txt", args.tracking_uri, args.experiment)
    jobs = planned_jobs(profile, args.parts)
    planned = planned_hashes(profile, [j for js in jobs.values() for j in js], args.overrides)
    missing = missing_runs(args.tracking_uri, args.experiment, planned, args.llm_build, args.numeric_domain)
    print(json.dumps({"planned": len(planned), "missing": [list(m) for m in missing]}), flush=True)
    if args.dry_run:
        return 0
    t0 = time.time()
    if missing and not args.build_only:
        print(estimate_wall_time(missing, profile["budget"], args.n_jobs, record_seconds()), flush=True)
        launch(missing, profile, args.overrides, args.tracking_uri, args.n_jobs, args.runs_dir, args.launcher)
        print(f"launched runs done: {(time.time() - t0) / 3600:.2f} h wall time", flush=True)
    build_outputs(args.tracking_uri, args.experiment, jobs, planned, out, f"{args.profile} profile",
                  references=references_for(args.reference_runs, profile, args.overrides), llm_build=args.llm_build,
                  numeric=args.numeric_domain)
    write_meta(out, "python -m prompted_explore.campaign.reproduce " + masked_uri(" ".join(argv if argv is not None else sys.argv[1:])),
               ROOT, profile=args.profile, parts=args.parts,
               seeds=sorted({s for js in jobs.values() for _, s, _ in js}), planned_runs=len(planned),
               launched=[] if args.build_only else [list(m) for m in missing],
               missing=[list(m) for m in missing] if args.build_only else [], wall_time_s=round(time.time() - t0, 1))
    if args.record and args.records is None:
        record_runs(args.tracking_uri, args.experiment, planned, out, args.llm_build, args.numeric_domain)
    print((out / "summary.md").read_text())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
