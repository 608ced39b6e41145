"""make tables: every results folder built from training runs is rebuilt from its committed run records, and its
.md and .csv files equal the committed ones byte for byte (issue 44.2). The full rebuild (every folder, ~35 min
on 2 cores) is in the slow tier; the fast tier checks that the records are complete, compact and machine-path
free, that each folder's manifest names exactly the runs of its committed runs.csv, and rebuilds Table I."""

from __future__ import annotations

import re

import pandas as pd
import pytest

from prompted_explore.campaign import tables
from prompted_explore.tracking import run_records as rr

RECIPE = tables.load_recipe()
POOL = tables.RESULTS / "records"
MACHINE_PATH = re.compile(r"(?<![\w.])/(work|root|home|tmp|Users|mnt)/")


def test_every_record_is_compact_and_names_no_machine_path():
    files = sorted(POOL.glob("*.json"))
    assert len(files) >= 100
    for path in files:
        text = path.read_text()
        assert path.stat().st_size <= 100_000, f"{path.name}: {path.stat().st_size:,} bytes"
        assert not MACHINE_PATH.search(text), f"{path.name} names a machine path: {MACHINE_PATH.search(text).group(0)}"
        record = rr.read_record(path)
        assert record["tags"].get("config_hash") and record["history"].get("eval/success_rate")


@pytest.mark.parametrize("folder", list(RECIPE))
def test_each_manifest_names_exactly_the_runs_of_its_committed_tables(folder):
    ids = rr.manifest_ids(tables.RESULTS / RECIPE[folder]["records"])
    assert len(ids) == len(set(ids))
    committed = pd.read_csv(tables.RESULTS / folder / "runs.csv")
    assert sorted(ids) == sorted(committed["run_id"])
    loaded = rr.load_records(tables.RESULTS / RECIPE[folder]["records"])
    assert [r["tags"]["config_hash"] for r in loaded] == \
        committed.set_index("run_id").loc[ids, "tags.config_hash"].tolist()  # every run's config hash unchanged


def test_a_broken_recipe_is_refused_by_name(tmp_path):
    bad = tmp_path / "tables.yaml"
    bad.write_text("table1:\n  records: nowhere.txt\n  steps: []\n")
    with pytest.raises(tables.RecipeError, match="nowhere.txt does not exist"):
        tables.load_recipe(bad)
    bad.write_text("table1:\n  steps: [x]\n")
    with pytest.raises(tables.RecipeError, match="needs `records`"):
        tables.load_recipe(bad)
    with pytest.raises(tables.RecipeError, match="no folder nope"):
        tables.build(tmp_path, only=["nope"])


def test_table_one_rebuilds_from_the_records_byte_for_byte(tmp_path):
    """Table I's build step alone (the paired statistics take minutes: the slow test below)."""
    spec = {**RECIPE["table1"], "steps": RECIPE["table1"]["steps"][:1]}
    tables.build(tmp_path, recipe={"table1": spec})
    bad = tables.differences(tmp_path, ["table1"])
    assert not [b for b in bad if not b.startswith("table1/comparisons")], bad
    written = {p.name for p in (tmp_path / "table1").iterdir()}
    assert {"table1.md", "table1.csv", "ablation.md", "runs.csv", "time_to_success.png"} <= written


@pytest.mark.slow
def test_every_folder_rebuilds_from_the_records_byte_for_byte(tmp_path):
    tables.build(tmp_path)
    assert tables.differences(tmp_path, list(RECIPE)) == []


NUMBER = re.compile(r"(?<!issue )(?<!issues )\d[\d,]*\.\d+")
# The few README numbers that no rebuilt file holds, each with where it comes from (checked by hand, 2026-12-24)
NOT_REBUILT = {
    ("table1", "66.9"): "the superseded pinned rerun's seeds 0 and 2 (a table of 2026-12-16, runs no longer in the manifest)",
    ("confirmation", "11.9"): "a per-seed difference, LLM guide − heuristic policy, seed 5 (runs.csv − reference_runs.csv)",
    ("window", "0.0956"): "critic losses of two runs' training logs at step 523 (train/* curves are not kept in a record)",
    ("window", "0.0961"): "the same",
}


def _rebuilt_values() -> tuple[str, set[str]]:
    """What the rebuilt files say: their text (commas dropped), and every runs.csv / reference_runs.csv value and
    per-method mean as a README writes it (a fraction as a percentage with one decimal, or with 1-4 decimals)."""
    text = "".join(p.read_text() for f in RECIPE for p in (tables.RESULTS / f).glob("*")
                   if p.suffix in (".md", ".csv") and p.name != "README.md").replace(",", "")
    values: set[str] = set()
    frames = [pd.read_csv(tables.RESULTS / f / "runs.csv") for f in RECIPE]
    frames += [pd.read_csv(p) for p in tables.RESULTS.rglob("reference_runs.csv") if "archive" not in p.parts]
    for df in frames:
        method = df["tags.method"] if "tags.method" in df else df.get("policy")
        numeric = df.apply(pd.to_numeric, errors="coerce")
        means = numeric.groupby(method.values).mean() if method is not None else numeric.iloc[0:0]
        for v in pd.concat([numeric.stack(), means.stack()]):
            values |= {f"{v * 100:.1f}", f"{v:.1f}", f"{v:.2f}", f"{v:.3f}", f"{v:.4f}"}
    return text, values


def test_the_numbers_of_the_results_readmes_are_in_what_make_tables_rebuilds():
    """Every decimal number in the README of a folder that make tables rebuilds is in a rebuilt file (a table, a
    runs.csv value or a per-method mean), or is one of NOT_REBUILT, named with its source."""
    text, values = _rebuilt_values()
    missing = []
    for folder in RECIPE:
        for n in NUMBER.findall((tables.RESULTS / folder / "README.md").read_text()):
            bare = n.replace(",", "")
            if bare not in text and bare not in values and (folder, n) not in NOT_REBUILT:
                missing.append(f"{folder}: {n}")
    assert not missing, missing
