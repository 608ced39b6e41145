#!/usr/bin/env bash
# The pre-registered confirmation (experiments/protocols/confirm.md), run as single runs in a queue rather than the
# protocol's one joblib multirun, so a session that ends mid-way loses at most one checkpoint interval: the same
# overrides (experiment, seed, budget=paper, eval_set=heldout) give the same config hashes; each run is its own
# process, started from the clean worktree at the frozen commit; PROMPTED_EXPLORE_CONCURRENT_JOBS=2 gives every
# job the CPU share it has in the protocol's two-job sweep (the embedded model at 1 thread), with a second queue
# (or other work) beside it. Order: the protocol multirun's (method-major; the gate last, after its seed's LLM run).
#   git worktree add /work/confirm 6c88b9e
#   cp -a .venv /work/confirm-venv   # (done 2026-12-17, before main's llama build changed: see below; if it is
#                                     # gone, `make install` inside /work/confirm builds the frozen Makefile's install)
#   nohup bash experiments/scripts/confirm/queue.sh [jobs] > /work/confirm/queue.out 2>&1 &
# jobs default: every (method, seed) of the protocol; a run whose folder holds its final evaluation is skipped, a
# killed one continues from its last checkpoint (resume=auto).
set -u
wt=/work/confirm
# the frozen commit's install: its Makefile built llama-cpp-python with llamafile's sgemm and REPACK on (main's
# build turns both off from 2026-12-17, which changes the embedded model's rounding); a copy of the venv every run
# of this protocol so far used, so the confirmation's LLM runs keep the decoder they started with
py=/work/confirm-venv/bin/python
jobs=${1:-"$(for m in sac_shaping heuristic_sac_shaping llm_sac_shaping llm_sac_ppo_gate; do for s in 5 6 7 8 9; do printf '%s:%s ' $m $s; done; done)"}
cd "$wt" || exit 1
[ "$(git rev-parse HEAD)" = 6c88b9e497fe0aa1ba51f403b442bd5a2729e9fe ] || { echo "worktree is not at the frozen commit"; exit 1; }
[ -z "$(git status --porcelain --untracked-files=no)" ] || { echo "worktree has changes"; exit 1; }
mkdir -p outputs/confirm/logs
for job in $jobs; do
  m=${job%%:*}; s=${job##*:}
  [ -f outputs/confirm/runs/${m}__seed$s/final_eval.csv ] && { echo "$m $s: finished, skipped"; continue; }
  start=$(date -u +%FT%TZ); t0=$(date +%s)
  PROMPTED_EXPLORE_CONCURRENT_JOBS=2 PYTHONPATH=$wt/src "$py" -m prompted_explore.train \
    experiment=$m seed=$s budget=paper eval_set=heldout \
    logger.tracking_uri=sqlite:///$wt/outputs/confirm/mlflow.db logger.progress_bar=false resume=auto \
    hydra.run.dir=$wt/outputs/confirm/runs/${m}__seed$s > outputs/confirm/logs/${m}__seed$s.log 2>&1
  echo "$m $s rc=$? commit=$(git rev-parse --short HEAD) start=$start wall_s=$(( $(date +%s) - t0 ))" >> outputs/confirm/walltimes.txt
done
