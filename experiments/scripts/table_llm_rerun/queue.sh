#!/usr/bin/env bash
# Issue 25.7: Table I's LLM rows (llm_sac_shaping, llm_sac_ppo_gate; seeds 0-4) rerun on the batch-invariant llama
# build, all at one commit (633f21c, a clean worktree) into the pinned store /work/pin17/mlflow.db beside the
# unguided rows. Seed 0's llm_sac_shaping ran first, beside sac_shaping (issue 26.3's measurement,
# ../bench26/side_by_side_2026-12-17.sh); every gate runs after its seed's LLM run, at the same commit, so its SAC
# phase forks from that run's snapshot (the key names the commit) and its window is served from the same proposal
# cache. Single runs in a queue (same overrides as the multirun, hence the same config hashes); finished runs are
# skipped, a killed one resumes from its checkpoint. Two queues side by side use the two cores:
#   git worktree add /work/bench26 633f21c
#   nohup bash experiments/scripts/table_llm_rerun/queue.sh "llm_sac_ppo_gate:0 llm_sac_shaping:1 llm_sac_ppo_gate:1 llm_sac_shaping:3 llm_sac_ppo_gate:3" > /work/bench26_out/queue1.out 2>&1 &
#   nohup bash experiments/scripts/table_llm_rerun/queue.sh "llm_sac_shaping:2 llm_sac_ppo_gate:2 llm_sac_shaping:4 llm_sac_ppo_gate:4" > /work/bench26_out/queue2.out 2>&1 &
# then: python -m prompted_explore.campaign.reproduce --profile paper --parts table ablation --build-only \
#   --tracking-uri sqlite:////work/pin17/mlflow.db --out experiments/results/paper_pinned   (counts this build's LLM runs only)
set -u
wt=/work/bench26
out=/work/bench26_out
py=/work/main/.venv/bin/python  # main's install: the batch-invariant llama build (make install, 2026-12-17)
cd "$wt" || exit 1
[ "$(git rev-parse --short HEAD)" = 633f21c ] || { echo "worktree is not at 633f21c"; exit 1; }
[ -z "$(git status --porcelain --untracked-files=no)" ] || { echo "worktree has changes"; exit 1; }
mkdir -p "$out/logs"
for job in $1; do
  m=${job%%:*}; s=${job##*:}
  [ -f "$out/runs/${m}__seed$s/final_eval.csv" ] && { echo "$m $s: finished, skipped"; continue; }
  start=$(date -u +%FT%TZ); t0=$(date +%s)
  PROMPTED_EXPLORE_CONCURRENT_JOBS=2 PYTHONPATH=$wt/src "$py" -m prompted_explore.train experiment=$m seed=$s budget=paper \
    logger.tracking_uri=sqlite:////work/pin17/mlflow.db logger.progress_bar=false resume=auto \
    paths.proposal_cache=$out/proposal_cache.sqlite hydra.run.dir=$out/runs/${m}__seed$s > "$out/logs/${m}__seed$s.log" 2>&1
  echo "$m $s rc=$? commit=633f21c start=$start wall_s=$(( $(date +%s) - t0 ))" >> "$out/walltimes.txt"
done
