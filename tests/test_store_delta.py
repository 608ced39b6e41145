"""store_delta: a session's rows as a small file; base + deltas rebuilds the store row for row."""

from __future__ import annotations

import gzip
import shutil
import sqlite3

import pytest

from prompted_explore.campaign.store_delta import apply_delta, build, differences, make_delta

SCHEMA = """
CREATE TABLE runs (run_uuid TEXT PRIMARY KEY, status TEXT, end_time INTEGER);
CREATE TABLE metrics (key TEXT, value REAL, step INTEGER, run_uuid TEXT, is_nan BOOLEAN,
                      PRIMARY KEY (key, step, run_uuid, value, is_nan));
CREATE TABLE tags (key TEXT, value TEXT, run_uuid TEXT, PRIMARY KEY (key, run_uuid));
"""


def _store(path, runs=("a",)):
    db = sqlite3.connect(path)
    db.executescript(SCHEMA)
    for run in runs:
        db.execute("INSERT INTO runs VALUES (?, 'FINISHED', 1)", (run,))
        db.executemany("INSERT INTO metrics VALUES ('eval/success_rate', ?, ?, ?, 0)",
                       [(s / 10, s, run) for s in range(10)])
        db.execute("INSERT INTO tags VALUES ('note', 'x', ?)", (run,))
    db.commit()
    db.close()
    return path


def _session(ref, cur):
    """What a session does to the store: a new run (a RUNNING row first), a finished one, a deleted tag, a NaN."""
    shutil.copyfile(ref, cur)
    db = sqlite3.connect(cur)
    db.execute("INSERT INTO runs VALUES ('b', 'RUNNING', NULL)")
    db.execute("INSERT INTO metrics VALUES ('eval/success_rate', NULL, 0, 'b', 1)")
    db.execute("UPDATE runs SET status = 'FINISHED', end_time = 7 WHERE run_uuid = 'b'")
    db.execute("UPDATE tags SET value = 'y' WHERE run_uuid = 'a'")
    db.execute("INSERT INTO tags VALUES ('gone', 'z', 'b')")
    db.execute("DELETE FROM tags WHERE key = 'gone'")
    db.execute("DELETE FROM metrics WHERE run_uuid = 'a' AND step = 9")
    db.commit()
    db.close()


def test_base_plus_delta_is_the_current_store(tmp_path):
    ref, cur = _store(tmp_path / "ref.db"), tmp_path / "cur.db"
    _session(ref, cur)
    counts = make_delta(cur, ref, tmp_path / "d.sqlite.gz")
    assert counts == {"runs": (1, 0), "metrics": (1, 1), "tags": (1, 0)}
    assert differences(ref, cur)  # the session changed the store
    gz = tmp_path / "base.db.gz"
    with ref.open("rb") as f, gzip.open(gz, "wb") as g:
        shutil.copyfileobj(f, g)
    build(gz, [tmp_path / "d.sqlite.gz"], tmp_path / "rebuilt.db")
    assert differences(tmp_path / "rebuilt.db", cur) == {}
    row = sqlite3.connect(tmp_path / "rebuilt.db").execute("SELECT status, end_time FROM runs WHERE run_uuid = 'b'")
    assert row.fetchone() == ("FINISHED", 7)


def test_deltas_apply_in_order_and_a_delta_holds_only_new_rows(tmp_path):
    ref, mid, cur = _store(tmp_path / "ref.db"), tmp_path / "mid.db", tmp_path / "cur.db"
    _session(ref, mid)
    make_delta(mid, ref, tmp_path / "1.sqlite.gz")
    shutil.copyfile(mid, cur)
    with sqlite3.connect(cur) as db:
        db.execute("INSERT INTO runs VALUES ('c', 'FINISHED', 9)")
    counts = make_delta(cur, mid, tmp_path / "2.sqlite.gz")
    assert counts == {"runs": (1, 0)}
    build(ref, [tmp_path / "1.sqlite.gz", tmp_path / "2.sqlite.gz"], tmp_path / "rebuilt.db")
    assert differences(tmp_path / "rebuilt.db", cur) == {}


def test_no_change_writes_no_file(tmp_path):
    ref = _store(tmp_path / "ref.db")
    assert make_delta(ref, ref, tmp_path / "d.sqlite.gz") == {}
    assert not (tmp_path / "d.sqlite.gz").exists()


def test_another_schema_is_refused_and_nothing_is_written(tmp_path):
    ref, cur = _store(tmp_path / "ref.db"), _store(tmp_path / "cur.db")
    with sqlite3.connect(cur) as db:
        db.execute("CREATE TABLE extra (x INTEGER)")
    with pytest.raises(ValueError, match="only here \\['extra'\\]"):
        make_delta(cur, ref, tmp_path / "d.sqlite.gz")
    assert not (tmp_path / "d.sqlite.gz").exists()


def test_a_delta_for_a_table_the_store_lacks_is_refused(tmp_path):
    ref, cur = _store(tmp_path / "ref.db"), tmp_path / "cur.db"
    _session(ref, cur)
    make_delta(cur, ref, tmp_path / "d.sqlite.gz")
    other = tmp_path / "other.db"
    with sqlite3.connect(other) as db:
        db.execute("CREATE TABLE runs (run_uuid TEXT PRIMARY KEY, status TEXT, end_time INTEGER)")
    with pytest.raises(ValueError, match="tables not in the store .*: metrics, tags"):
        apply_delta(other, tmp_path / "d.sqlite.gz")
    assert sqlite3.connect(other).execute("SELECT count(*) FROM runs").fetchone() == (0,)  # nothing applied


def test_a_missing_store_is_an_error_not_an_empty_store(tmp_path):
    ref = _store(tmp_path / "ref.db")
    with pytest.raises(FileNotFoundError, match="no store at .*nope.db"):
        make_delta(tmp_path / "nope.db", ref, tmp_path / "d.sqlite.gz")
    with pytest.raises(FileNotFoundError, match="no store at .*nope.db"):
        make_delta(ref, tmp_path / "nope.db", tmp_path / "d.sqlite.gz")
    assert not (tmp_path / "nope.db").exists() and not (tmp_path / "d.sqlite.gz").exists()
