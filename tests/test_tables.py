"""make tables: every results folder built from training runs is rebuilt from its committed run records, and its
.md and .csv files equal the committed ones byte for byte (issue 44.2). The full rebuild (every folder, ~12 min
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
