#!/usr/bin/env bash
# Attribution runs (issue 25.3) under the CPU pin, at the worktree's commit, two queues side by side as a
# 2-job sweep (PROMPTED_EXPLORE_CONCURRENT_JOBS=2: the embedded model takes 1 thread), into the pinned store
# /work/pin17/mlflow.db that holds SAC + shaping seeds 0-4. Usage: queue.sh "method:seed method:seed ..."
cd /work/attr/wt
for job in $1; do
  m=${job%%:*}; s=${job##*:}
  start=$(date -u +%FT%TZ); t0=$(date +%s)
  PROMPTED_EXPLORE_CONCURRENT_JOBS=2 PYTHONPATH=/work/attr/wt/src /work/main/.venv/bin/python -m prompted_explore.train \
    experiment=$m seed=$s budget=paper \
    logger.tracking_uri=sqlite:////work/pin17/mlflow.db logger.progress_bar=false resume=auto \
    hydra.run.dir=/work/attr/runs/${m}__seed$s > /work/attr/${m}__seed$s.log 2>&1
  echo "$m $s rc=$? commit=$(git rev-parse --short HEAD) start=$start wall_s=$(( $(date +%s) - t0 ))" >> /work/attr/walltimes.txt
done
