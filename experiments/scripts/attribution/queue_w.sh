#!/usr/bin/env bash
# Window runs (issue 25.4) under the CPU pin, at the worktree /work/win/wt's commit, into the pinned store, as a 2-job
# sweep. Usage: queue_w.sh "method:seed:t_guide ..." (the same overrides reproduce plans: experiment, seed,
# budget=paper, guidance.t_guide=T, so the config hash is the planned one).
cd /work/win/wt
for job in $1; do
  IFS=: read -r m s t <<< "$job"
  start=$(date -u +%FT%TZ); t0=$(date +%s)
  PROMPTED_EXPLORE_CONCURRENT_JOBS=2 PYTHONPATH=/work/win/wt/src /work/main/.venv/bin/python -m prompted_explore.train \
    experiment=$m seed=$s budget=paper guidance.t_guide=$t run_name=${m}__tguide${t}__seed$s \
    logger.tracking_uri=sqlite:////work/pin17/mlflow.db logger.progress_bar=false resume=auto \
    hydra.run.dir=/work/attr/runs/${m}__tguide${t}__seed$s > /work/attr/${m}__tguide${t}__seed$s.log 2>&1
  echo "$m $s t_guide=$t rc=$? commit=$(git rev-parse --short HEAD) start=$start wall_s=$(( $(date +%s) - t0 ))" >> /work/attr/walltimes.txt
done
