#!/usr/bin/env bash
# Session of 2026-12-24 (a fresh AMD EPYC, AVX2; sessions 12-14's window runs were lost with their machines or with a
# submission too big to land, so they run again here): queue_2026-12-18.sh's jobs (method:seed[:t_guide] at the clean
# worktree $WT, into the restored store), plus a store save after every finished job (session_store.sh save: this
# session's delta files, under a lock the two lanes share), so a commit after any run keeps it.
#   WT=/work/wt2 nohup bash experiments/scripts/table_llm_rerun/queue_2026-12-24.sh "heuristic_sac_shaping:2:1000 ..." > /work/out/qA.out 2>&1 &
set -u
here=$(cd "$(dirname "$0")" && pwd)
out=${OUT:-/work/out}
for job in $1; do
  bash "$here/queue_2026-12-18.sh" "$job"
  flock "$out/save.lock" bash "$here/session_store.sh" save
done
# Then, per lane, the heuristic guide at T = 5,000 on this AMD machine (seeds 0-4; their Intel runs of 2026-12-16 stay
# in the store): every window pair against T = 5,000 then lies in one numeric domain (the 2026-12-22 note):
#   (while kill -0 <lane pid>; do sleep 20; done; WT=/work/wt2 bash .../queue_2026-12-24.sh "heuristic_sac_shaping:0 ...") &
