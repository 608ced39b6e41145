"""A session's additions to a SQLite store (the MLflow store, the proposal cache) as a small file of its own.

Why: the paper-scale runs span sessions on machines that may be fresh, so what survives is what is committed. A
whole MLflow store is ~320 MB (~42 MB gzipped) and grows with every run; committing it anew at each save made one
session's submission too big to land (2026-12-22: three saves, every run of that session lost). A delta holds only
the rows a session added or changed (a paper-scale run is ~19,000 metric rows, ~0.2 MB gzipped), so a session can
save after every run at little cost, and a store is rebuilt as base + the deltas in name order.

A delta is itself a SQLite file: for each table, the rows of the current store that the reference store lacks
(``SELECT * ... EXCEPT SELECT * ...``: new rows and the new versions of changed ones, applied with INSERT OR REPLACE
on the table's primary key), and in ``__deleted__<table>`` the primary keys of rows the current store no longer has.
``make_delta`` checks its own work: the reference with the delta applied must equal the current store, table by
table, or it raises and writes nothing.
"""

from __future__ import annotations

import argparse
import gzip
import shutil
import sqlite3
import tempfile
from pathlib import Path

DELETED = "__deleted__"


def _tables(db: sqlite3.Connection, schema: str = "main") -> list[str]:
    rows = db.execute(f"SELECT name FROM {schema}.sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%'")
    return sorted(name for (name,) in rows)


def _columns(db: sqlite3.Connection, table: str, schema: str = "main") -> list[str]:
    return [row[1] for row in db.execute(f'PRAGMA {schema}.table_info("{table}")')]


def _primary_key(db: sqlite3.Connection, table: str) -> list[str]:
    """The table's primary-key columns in key order; every column where it declares none (rows are then their key)."""
    info = list(db.execute(f'PRAGMA main.table_info("{table}")'))
    key = [row[1] for row in sorted((r for r in info if r[5] > 0), key=lambda r: r[5])]
    return key or [row[1] for row in info]


def _same_schema(db: sqlite3.Connection, other: str) -> None:
    """Both stores must hold the same tables with the same columns (a migrated store is another store)."""
    mine, theirs = _tables(db), _tables(db, other)
    if mine != theirs:
        raise ValueError(f"the stores hold other tables: only here {sorted(set(mine) - set(theirs))}, "
                         f"only in the reference {sorted(set(theirs) - set(mine))}")
    for table in mine:
        if _columns(db, table) != _columns(db, table, other):
            raise ValueError(f"table {table} has other columns in the two stores")


def _existing(*paths: Path) -> None:
    """sqlite3.connect and ATTACH create a missing file as an empty store: refuse a path that is not there instead."""
    for path in paths:
        if not Path(path).is_file():
            raise FileNotFoundError(f"no store at {path}")


def _ungzipped(path: Path, tmp: Path) -> Path:
    """A .gz file's content in tmp (a plain file is used as it is)."""
    if path.suffix != ".gz":
        return path
    out = tmp / path.stem
    with gzip.open(path, "rb") as src, out.open("wb") as dst:
        shutil.copyfileobj(src, dst)
    return out


def _write_gz(src: Path, dst: Path) -> None:
    """gzip -n: no name or time in the header, so the same rows give the same bytes."""
    dst.parent.mkdir(parents=True, exist_ok=True)
    part = dst.with_name(dst.name + ".part")
    with src.open("rb") as f, part.open("wb") as raw, gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as gz:
        shutil.copyfileobj(f, gz)
    part.replace(dst)


def _fill_delta(db: sqlite3.Connection) -> dict[str, tuple[int, int]]:
    """Fill the attached schema `delta` with main's rows that `ref` lacks; per table (rows to put, keys to delete)."""
    counts = {}
    for table in _tables(db):
        cols = ", ".join(f'"{c}"' for c in _columns(db, table))
        key = ", ".join(f'"{c}"' for c in _primary_key(db, table))
        db.execute(f'CREATE TABLE delta."{table}" AS SELECT {cols} FROM main."{table}" '
                   f'EXCEPT SELECT {cols} FROM ref."{table}"')
        db.execute(f'CREATE TABLE delta."{DELETED}{table}" AS SELECT {key} FROM ref."{table}" '
                   f'EXCEPT SELECT {key} FROM main."{table}"')
        put = db.execute(f'SELECT count(*) FROM delta."{table}"').fetchone()[0]
        gone = db.execute(f'SELECT count(*) FROM delta."{DELETED}{table}"').fetchone()[0]
        for name, n in ((table, put), (f"{DELETED}{table}", gone)):
            if n == 0:
                db.execute(f'DROP TABLE delta."{name}"')
        if put or gone:
            counts[table] = (put, gone)
    return counts


def apply_delta(store: Path, delta: Path) -> dict[str, tuple[int, int]]:
    """Apply one delta (plain or .gz) to a plain SQLite store in place; per table (rows put, keys deleted)."""
    _existing(store, delta)
    with tempfile.TemporaryDirectory() as tmp:
        plain = _ungzipped(Path(delta), Path(tmp))
        db = sqlite3.connect(store)
        try:
            db.execute("ATTACH DATABASE ? AS delta", (str(plain),))
            missing = {n.removeprefix(DELETED) for n in _tables(db, "delta")} - set(_tables(db))
            if missing:  # checked before any row moves
                raise ValueError(f"{delta}: tables not in the store {store}: {', '.join(sorted(missing))}")
            counts = {}
            with db:
                for name in _tables(db, "delta"):
                    table = name.removeprefix(DELETED)
                    if name.startswith(DELETED):
                        key = _columns(db, name, "delta")
                        match = " AND ".join(f'main."{table}"."{c}" IS d."{c}"' for c in key)
                        n = db.execute(f'DELETE FROM main."{table}" WHERE EXISTS '
                                       f'(SELECT 1 FROM delta."{name}" d WHERE {match})').rowcount
                        counts[table] = (counts.get(table, (0, 0))[0], n)
                    else:
                        cols = ", ".join(f'"{c}"' for c in _columns(db, name, "delta"))
                        n = db.execute(f'INSERT OR REPLACE INTO main."{table}" ({cols}) '
                                       f'SELECT {cols} FROM delta."{name}"').rowcount
                        counts[table] = (n, counts.get(table, (0, 0))[1])
            db.execute("DETACH DATABASE delta")
        finally:
            db.close()
    return counts


def differences(a: Path, b: Path) -> dict[str, int]:
    """Rows in one store and not the other, per table (empty: the two hold the same rows)."""
    _existing(a, b)
    db = sqlite3.connect(a)
    try:
        db.execute("ATTACH DATABASE ? AS other", (str(b),))
        _same_schema(db, "other")
        out = {}
        for table in _tables(db):
            n = sum(db.execute(f'SELECT count(*) FROM (SELECT * FROM {x}."{table}" EXCEPT SELECT * FROM {y}."{table}")')
                    .fetchone()[0] for x, y in (("main", "other"), ("other", "main")))
            if n:
                out[table] = n
        return out
    finally:
        db.close()


def build(base: Path, deltas: list[Path], out: Path) -> None:
    """A plain store at out: the base (plain or .gz) with each delta applied in the order given."""
    _existing(base, *deltas)
    with tempfile.TemporaryDirectory() as tmp:
        part = out.with_name(out.name + ".part")
        shutil.copyfile(_ungzipped(Path(base), Path(tmp)), part)
    for delta in deltas:
        apply_delta(part, delta)
    part.replace(out)


def make_delta(current: Path, reference: Path, out: Path) -> dict[str, tuple[int, int]]:
    """Write the gzipped delta that turns the plain store `reference` into `current`; checked before it is written.

    `current` may be in use (a run logging to it): its rows are read from a consistent copy (sqlite backup)."""
    _existing(current, reference)
    with tempfile.TemporaryDirectory() as tmp:
        snap, plain = Path(tmp) / "current.sqlite", Path(tmp) / "delta.sqlite"
        with sqlite3.connect(current) as src, sqlite3.connect(snap) as dst:
            src.backup(dst)
        db = sqlite3.connect(snap)
        try:
            db.execute("ATTACH DATABASE ? AS ref", (str(reference),))
            db.execute("ATTACH DATABASE ? AS delta", (str(plain),))
            _same_schema(db, "ref")
            with db:
                counts = _fill_delta(db)
        finally:
            db.close()
        check = Path(tmp) / "check.sqlite"
        shutil.copyfile(reference, check)
        apply_delta(check, plain)
        left = differences(check, snap)
        if left:
            raise RuntimeError(f"reference + delta differs from the current store in {left}: nothing written")
        if counts:  # no change: no file (a delta written earlier stays as it is)
            with sqlite3.connect(plain) as d:
                d.execute("VACUUM")
            _write_gz(plain, Path(out))
    return counts


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build", help="base (+ deltas in order) -> a plain store")
    b.add_argument("base", type=Path)
    b.add_argument("out", type=Path)
    b.add_argument("deltas", type=Path, nargs="*")
    m = sub.add_parser("make", help="the delta that turns a plain reference store into the current one")
    m.add_argument("current", type=Path)
    m.add_argument("reference", type=Path)
    m.add_argument("out", type=Path)
    d = sub.add_parser("diff", help="rows in one plain store and not the other, per table")
    d.add_argument("a", type=Path)
    d.add_argument("b", type=Path)
    args = parser.parse_args(argv)
    if args.cmd == "build":
        build(args.base, args.deltas, args.out)
        print(f"{args.out}: {args.base.name} + {len(args.deltas)} delta(s)")
    elif args.cmd == "make":
        counts = make_delta(args.current, args.reference, args.out)
        print(f"{args.out}: {args.out.stat().st_size:,} bytes; rows put / keys deleted per table: {counts}"
              if counts else f"{args.current}: no change against {args.reference}, {args.out} not written")
    else:
        left = differences(args.a, args.b)
        print(left or "same rows")
        raise SystemExit(1 if left else 0)


if __name__ == "__main__":
    main()
