#!/usr/bin/env bash
# Issue 26.3 side by side: SAC + shaping and LLM+SAC + shaping, seed 0, paper profile, one two-job joblib sweep at
# 633f21c (clean worktree), nothing else running, a fresh proposal cache; into the pinned store (/work/pin17), so the
# LLM run is also Table I's seed-0 LLM row on the batch-invariant build and the SAC run a same-seed rerun of the
# stored one (its metrics must equal the stored run's).
cd /work/bench26 || exit 1
t0=$(date +%s)
PYTHONPATH=/work/bench26/src /work/main/.venv/bin/python -m prompted_explore.train -m experiment=sac_shaping,llm_sac_shaping \
  seed=0 budget=paper hydra/launcher=joblib hydra.launcher.n_jobs=2 logger.tracking_uri=sqlite:////work/pin17/mlflow.db \
  logger.progress_bar=false resume=auto hydra.sweep.dir=/work/bench26_out/runs \
  paths.proposal_cache=/work/bench26_out/proposal_cache.sqlite
echo "rc=$? wall_s=$(( $(date +%s) - t0 )) start=$(date -u -d @$t0 +%FT%TZ)"
