#!/usr/bin/env bash
# The paper-scale runs of issue 25 span sessions on machines that may be fresh: what survives is what is committed.
#   session_store.sh restore   # at a session's start (after make install): the store, the proposal cache, the worktrees
#   session_store.sh save      # after each finished run and before a stop: this session's delta files (then commit)
# The store is experiments/results/paper_pinned/mlflow.db.gz (the base, frozen at b041d70, 2026-12-18) plus every
# file in store_deltas/ in name order; likewise the proposal cache (proposal_cache.sqlite.gz + its deltas; a killed
# LLM run replays its answers, so only the SAC compute is redone; 25.1: a cold and a warm cache give identical runs).
# A save writes only the rows this session added (prompted_explore.campaign.store_delta, checked before written):
# ~0.15 MB a run instead of the whole 42 MB store, whose re-commits made the 2026-12-22 submission too big to land.
# restore also keeps the store as it was restored ($store.ref) and names the session ($store.session), so every save
# of the session rewrites one delta file against that reference. Worktrees: the LLM rows and gates at 90bd488 (a gate
# forks from its donor's snapshot, whose key names the commit), the heuristic window runs at a3938d7.
set -eu
main=$(cd "$(dirname "$0")/../../.." && pwd)
dst=$main/experiments/results/paper_pinned
deltas=$dst/store_deltas
store=${STORE:-/work/pin17/mlflow.db}
cache=${CACHE:-/work/out/proposal_cache.sqlite}
sd() { PYTHONPATH=$main/src "$main/.venv/bin/python" -m prompted_explore.campaign.store_delta "$@"; }
restore_one() {  # restore_one <plain store> <base .gz> <delta prefix>
  if [ -f "$1" ]; then
    [ -f "$1.ref" ] && [ -f "$1.session" ] || { echo "$1 exists without $1.ref / $1.session: move it away first" >&2; exit 1; }
    echo "$1 exists: kept (session $(cat "$1.session"))"; return
  fi
  mkdir -p "$(dirname "$1")"
  # shellcheck disable=SC2046  # the delta files, in name order (none: the base alone)
  sd build "$2" "$1.ref" $(ls "$deltas/$3"-*.sqlite.gz 2>/dev/null | sort)
  cp "$1.ref" "$1"
  date -u +%Y-%m-%dT%H%MZ > "$1.session"
}
case "${1:-}" in
  restore)
    restore_one "$store" "$dst/mlflow.db.gz" mlflow
    restore_one "$cache" "$dst/proposal_cache.sqlite.gz" proposal_cache
    [ -d /work/wt ] || git -C "$main" worktree add /work/wt 90bd488
    [ -d /work/wt2 ] || git -C "$main" worktree add /work/wt2 a3938d7 ;;
  save)
    sd make "$store" "$store.ref" "$deltas/mlflow-$(cat "$store.session").sqlite.gz"
    sd make "$cache" "$cache.ref" "$deltas/proposal_cache-$(cat "$cache.session").sqlite.gz"
    "$main/.venv/bin/python" -c 'import sqlite3, sys; print("runs by status:", dict(sqlite3.connect(sys.argv[1]).execute(
      "select status, count(*) from runs group by status").fetchall()))' "$store" ;;
  *) echo "usage: $0 restore|save" >&2; exit 2 ;;
esac
