#!/usr/bin/env bash
# Session of 2026-12-18 (a new machine: AMD EPYC, AVX2; the earlier store /work/pin17 and its new-build LLM seed 0
# were lost with the old machine, so every LLM row reruns here). Issue 25.7's LLM rows and gates, and issue 25.4's
# window runs, at one commit (a clean worktree at $WT), into a copy of the committed attribution store
# (experiments/results/attribution/mlflow.db.gz gunzipped to /work/pin17/mlflow.db). Every gate runs after its seed's
# LLM run at the same commit, so its SAC phase forks from that run's snapshot. Jobs are method:seed or
# method:seed:t_guide (the overrides reproduce plans, hence the planned config hashes); a finished run is skipped, a
# killed one resumes from its checkpoint. Two queues side by side use the two cores:
#   git worktree add /work/wt <commit>
#   nohup bash experiments/scripts/table_llm_rerun/queue_2026-12-18.sh "llm_sac_shaping:0 llm_sac_ppo_gate:0 ..." > /work/out/q1.out 2>&1 &
set -u
wt=${WT:-/work/wt}
out=${OUT:-/work/out}
store=${STORE:-/work/pin17/mlflow.db}
py=/work/main/.venv/bin/python  # main's install (make install)
cd "$wt" || exit 1
[ -z "$(git status --porcelain --untracked-files=no)" ] || { echo "worktree has changes"; exit 1; }
commit=$(git rev-parse --short HEAD)
mkdir -p "$out/logs"
for job in $1; do
  IFS=: read -r m s t <<< "$job"
  name=${m}__seed$s; window=()
  [ -n "${t:-}" ] && { name=${m}__tguide${t}__seed$s; window=("guidance.t_guide=$t" "run_name=$name"); }
  [ -f "$out/runs/$name/final_eval.csv" ] && { echo "$name: finished, skipped"; continue; }
  start=$(date -u +%FT%TZ); t0=$(date +%s)
  PROMPTED_EXPLORE_CONCURRENT_JOBS=2 PYTHONPATH=$wt/src "$py" -m prompted_explore.train experiment=$m seed=$s budget=paper \
    "${window[@]}" logger.tracking_uri=sqlite:///$store logger.progress_bar=false resume=auto \
    paths.proposal_cache=$out/proposal_cache.sqlite hydra.run.dir=$out/runs/$name > "$out/logs/$name.log" 2>&1
  echo "$name rc=$? commit=$commit start=$start wall_s=$(( $(date +%s) - t0 ))" >> "$out/walltimes.txt"
done
