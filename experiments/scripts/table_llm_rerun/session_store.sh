#!/usr/bin/env bash
# The paper-scale runs of issue 25 span sessions on machines that may be fresh: what survives is what is committed.
#   session_store.sh restore   # at a session's start (after make install): the store, the proposal cache, the worktrees
#   session_store.sh save      # before it stops: a consistent copy of both, gzipped into paper_pinned/ (then commit)
# The store: experiments/results/paper_pinned/mlflow.db.gz (every current paper-scale run); the cache: its
# proposal_cache.sqlite.gz (a killed LLM run replays its answers, so only the SAC compute is redone; 25.1: a cold and
# a warm cache give identical runs). Worktrees: the LLM rows and gates at 90bd488 (a gate forks from its donor's
# snapshot, whose key names the commit), the heuristic window runs at a3938d7.
set -eu
main=$(cd "$(dirname "$0")/../../.." && pwd)
dst=$main/experiments/results/paper_pinned
store=${STORE:-/work/pin17/mlflow.db}
cache=${CACHE:-/work/out/proposal_cache.sqlite}
case "${1:-}" in
  restore)
    mkdir -p "$(dirname "$store")" "$(dirname "$cache")"
    [ -f "$store" ] && echo "$store exists: kept" || gunzip -c "$dst/mlflow.db.gz" > "$store"
    [ -f "$cache" ] && echo "$cache exists: kept" || gunzip -c "$dst/proposal_cache.sqlite.gz" > "$cache"
    [ -d /work/wt ] || git -C "$main" worktree add /work/wt 90bd488
    [ -d /work/wt2 ] || git -C "$main" worktree add /work/wt2 a3938d7 ;;
  save)
    tmp=$(mktemp -d)
    "$main/.venv/bin/python" - "$store" "$cache" "$tmp" <<'PY'
import sqlite3, sys
store, cache, tmp = sys.argv[1:]
for src, name in ((store, "mlflow.db"), (cache, "cache.sqlite")):  # consistent copies while runs write to them
    with sqlite3.connect(src) as a, sqlite3.connect(f"{tmp}/{name}") as b:
        a.backup(b)
db = sqlite3.connect(f"{tmp}/mlflow.db")
print("runs by status:", dict(db.execute("select status, count(*) from runs group by status").fetchall()))
print("proposals cached:", sqlite3.connect(f"{tmp}/cache.sqlite").execute("select count(*) from proposals").fetchone()[0])
PY
    gzip -n -9 -c "$tmp/mlflow.db" > "$dst/mlflow.db.gz"
    gzip -n -9 -c "$tmp/cache.sqlite" > "$dst/proposal_cache.sqlite.gz"
    rm -rf "$tmp" ;;
  *) echo "usage: $0 restore|save" >&2; exit 2 ;;
esac
