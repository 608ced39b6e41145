"""``make tables OUT=DIR``: rebuild every results folder's tables and figures from its committed run records.

Why: the results are kept in git as compact run records (``tracking.run_records``), not as MLflow stores, so a
fresh clone must be able to turn them back into every table the README and the results folders quote — and a
test must be able to check that what it gets equals what is committed, byte for byte. The recipe,
``experiments/results/tables.yaml``, names for each folder the manifest of its runs and the commands that write
its files; this module only substitutes the placeholders and runs the commands in order, so what it runs is what
a reader can copy from the recipe. Nothing is launched and no store is read (``reproduce --records`` builds only).

    python -m prompted_explore.campaign.tables --out DIR [--only table1 window ...] [--check]

``--check`` compares every ``.md`` and ``.csv`` written with the committed file of the same name and exits 1
naming those that differ (or that are not committed).
"""

from __future__ import annotations

import argparse
import filecmp
import shlex
import subprocess
import sys
import time
from pathlib import Path

import yaml

from prompted_explore.core.project import ROOT

RESULTS = ROOT / "experiments" / "results"
RECIPE = RESULTS / "tables.yaml"
COMPARED = (".md", ".csv")


class RecipeError(ValueError):
    """A tables.yaml that cannot be run (named, with what is wrong)."""


def load_recipe(path: Path = RECIPE) -> dict[str, dict]:
    """folder -> {"records": manifest path, "steps": [command, ...]}, in the recipe's order, checked."""
    recipe = yaml.safe_load(Path(path).read_text())
    if not isinstance(recipe, dict) or not recipe:
        raise RecipeError(f"{path}: expected a mapping of results folders")
    for folder, spec in recipe.items():
        if not isinstance(spec, dict) or not isinstance(spec.get("steps"), list) or not spec.get("records"):
            raise RecipeError(f"{path}: {folder} needs `records` (a manifest) and `steps` (a list of commands)")
        if not (Path(path).parent / spec["records"]).is_file():
            raise RecipeError(f"{path}: {folder}'s manifest {spec['records']} does not exist")
    return recipe


def step_argv(step: str, folder: str, spec: dict, out: Path, results: Path = RESULTS) -> list[str]:
    """One recipe step as the argv that runs it (``python -m prompted_explore.<module> ...``)."""
    text = step.format(out=out / folder, built=out, results=results, records=results / spec["records"])
    module, *args = shlex.split(text)
    return [sys.executable, "-m", f"prompted_explore.{module}", *args]


def build(out: Path, only: list[str] | None = None, recipe: dict | None = None, quiet: bool = True) -> dict[str, float]:
    """Run the recipe's steps for every folder (or ``only`` those, in recipe order); folder -> seconds taken."""
    recipe = recipe if recipe is not None else load_recipe()
    unknown = sorted(set(only or ()) - set(recipe))
    if unknown:
        raise RecipeError(f"no folder {', '.join(unknown)} in {RECIPE.name} (it has {', '.join(recipe)})")
    seconds = {}
    for folder, spec in recipe.items():
        if only and folder not in only:
            continue
        t0 = time.perf_counter()
        (out / folder).mkdir(parents=True, exist_ok=True)
        for step in spec["steps"]:
            argv = step_argv(step, folder, spec, out)
            done = subprocess.run(argv, cwd=ROOT, capture_output=quiet, text=True)
            if done.returncode:
                tail = (done.stderr or "").strip().splitlines()[-5:] if quiet else []
                raise RuntimeError(f"{folder}: `{shlex.join(argv[2:])}` exited {done.returncode}\n" + "\n".join(tail))
        seconds[folder] = time.perf_counter() - t0
        print(f"{folder}: {time.perf_counter() - t0:.0f} s -> {out / folder}", flush=True)
    return seconds


def differences(out: Path, folders: list[str], results: Path = RESULTS) -> list[str]:
    """The written .md/.csv files (directly in each folder) that differ from the committed ones, or are not committed."""
    bad = []
    for folder in folders:
        for path in sorted((out / folder).iterdir()):
            if path.suffix in COMPARED and path.is_file():
                committed = results / folder / path.name
                if not committed.is_file():
                    bad.append(f"{folder}/{path.name} (not committed)")
                elif not filecmp.cmp(path, committed, shallow=False):
                    bad.append(f"{folder}/{path.name}")
    return bad


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, required=True, help="where DIR/<folder>/ are written")
    ap.add_argument("--only", nargs="+", default=None, help="these folders (default: every folder of the recipe)")
    ap.add_argument("--check", action="store_true", help="compare the .md/.csv files with the committed ones")
    ap.add_argument("--verbose", action="store_true", help="show each step's output")
    args = ap.parse_args(argv)
    recipe = load_recipe()
    t0 = time.perf_counter()
    done = build(args.out, args.only, recipe, quiet=not args.verbose)
    print(f"{len(done)} folder(s) in {time.perf_counter() - t0:.0f} s")
    if args.check:
        bad = differences(args.out, list(done))
        print("\n".join(["differ from the committed files:", *bad]) if bad else "every .md and .csv equals the committed one")
        return 1 if bad else 0
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
