"""Every results folder under experiments/results carries a meta.json of one schema: what ran (command,
commit, date, wall time) and whether it is still the current result (status, superseded_by). The results
hold results only (the scripts that launched past campaigns are in git history; a campaign is a plan in conf/). Under
archive/ a folder is superseded (by a current one) or archived (a one-off that no current claim rests on); the
run records (records/) and the recipe that rebuilds the tables from them (tables.yaml) are no result."""

from __future__ import annotations

import json
import re
from datetime import datetime
from pathlib import Path

import pytest

RESULTS = Path(__file__).resolve().parents[1] / "experiments" / "results"
METAS = sorted(RESULTS.rglob("meta.json"))
HEX = re.compile(r"[0-9a-f]{7,40}")
STATUSES = ("current", "superseded", "archived")


def _id(path: Path) -> str:
    return str(path.parent.relative_to(RESULTS))


def test_there_are_results_to_check():
    assert RESULTS.is_dir() and len(METAS) > 10


@pytest.mark.parametrize("path", METAS, ids=_id)
def test_meta_json_follows_the_schema(path):
    meta = json.loads(path.read_text())
    assert isinstance(meta, dict)
    missing = {"command", "commit", "date", "wall_time_s", "status", "superseded_by"} - set(meta)
    assert not missing, f"missing keys {sorted(missing)}"

    assert isinstance(meta["command"], str) and meta["command"].strip()

    commit = meta["commit"]
    assert isinstance(commit, str) and commit.strip()
    # a 7-40 hex commit, or a short text naming the commits a folder was assembled from
    assert HEX.fullmatch(commit) or HEX.search(commit), f"commit names no git commit: {commit!r}"
    assert len(commit) <= 200

    assert isinstance(meta["date"], str)
    datetime.fromisoformat(meta["date"])  # ISO 8601

    wall = meta["wall_time_s"]
    assert wall is None or (isinstance(wall, int | float) and not isinstance(wall, bool) and wall >= 0)
    if wall is None:
        assert isinstance(meta.get("wall_time_note"), str) and meta["wall_time_note"].strip(), \
            "a null wall_time_s needs a wall_time_note saying why"

    assert meta["status"] in STATUSES
    by = meta["superseded_by"]
    if meta["status"] in ("current", "archived"):
        assert by is None, f"a{'n' if meta['status'] == 'archived' else ''} {meta['status']} result is superseded by nothing"
        if meta["status"] == "archived":
            assert isinstance(meta.get("archived_note"), str) and meta["archived_note"].strip()
    else:
        assert by is not None or (isinstance(meta.get("superseded_note"), str) and meta["superseded_note"].strip()), \
            "a superseded result names what replaced it (superseded_by or superseded_note)"
    if by is not None:
        assert isinstance(by, str) and not Path(by).is_absolute()
        target = (RESULTS / by).resolve()
        assert target.is_dir() and target.is_relative_to(RESULTS), f"superseded_by {by!r} is no folder of results"
        assert target != path.parent.resolve()
    if "superseded_note" in meta:
        assert isinstance(meta["superseded_note"], str)
    if "commit_source" in meta:
        assert isinstance(meta["commit_source"], str)


def test_current_results_apart_from_the_archive():
    """A folder at the top of experiments/results is a current result; everything under archive/ is superseded."""
    for path in METAS:
        status = json.loads(path.read_text())["status"]
        archived = path.relative_to(RESULTS).parts[0] == "archive"
        assert (status in ("superseded", "archived")) == archived, f"{_id(path)}: {status} belongs {'in' if status != 'current' else 'outside'} archive/"


def test_no_scripts_inside_the_results():
    scripts = sorted(str(p.relative_to(RESULTS)) for p in RESULTS.rglob("*") if p.is_file() and p.suffix in (".sh", ".py"))
    assert not scripts, f"results hold results, not scripts: {scripts}"


def test_every_folder_with_files_has_a_meta_json():
    without = []
    for folder in [RESULTS, *(p for p in RESULTS.rglob("*") if p.is_dir() and p != RESULTS / "records")]:
        if not any(p.is_file() and not (folder == RESULTS and p.name in ("README.md", "tables.yaml")) for p in folder.iterdir()):
            continue  # (the index of experiments/results and the tables' recipe are no result)
        chain = [folder, *folder.parents]
        chain = chain[:chain.index(RESULTS) + 1]
        if not any((d / "meta.json").is_file() for d in chain):
            without.append(str(folder.relative_to(RESULTS)))
    assert not without, f"results folders without a meta.json (own or a parent's): {without}"


def test_write_meta_fills_the_schema_defaults(tmp_path, monkeypatch):
    from prompted_explore.core import run_environment

    monkeypatch.setattr(run_environment, "environment", lambda: {"python": "x"})
    root = Path(__file__).resolve().parents[1]
    meta = json.loads(run_environment.write_meta(tmp_path / "a", "python x.py", root).read_text())
    assert meta["status"] == "current" and meta["superseded_by"] is None
    assert meta["wall_time_s"] is None and meta["wall_time_note"]
    assert meta["environment"] == {"python": "x"}
    datetime.fromisoformat(meta["date"])

    meta = json.loads(run_environment.write_meta(tmp_path / "b", "python x.py", root, wall_time_s=1.5,
                                                 status="superseded", superseded_by="table1").read_text())
    assert meta["wall_time_s"] == 1.5 and "wall_time_note" not in meta
    assert meta["status"] == "superseded" and meta["superseded_by"] == "table1"
    assert list(meta)[:3] == ["command", "commit", "date"] and list(meta)[-1] == "environment"
