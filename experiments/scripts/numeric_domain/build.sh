#!/usr/bin/env bash
# numeric_domain/: Table I on this machine's numeric domain only, the LLM - SAC comparison in one domain, and the
# domain effect on SAC + shaping (Intel runs from paper_pinned at 1786b8f against their AMD reruns).
set -eu
cd "$(dirname "$0")/../../.."
OUT=${1:-experiments/results/numeric_domain}
PY=.venv/bin/python
$PY -m prompted_explore.campaign.reproduce --profile paper --parts table --build-only --numeric-domain current \
  --tracking-uri sqlite:////work/pin17/mlflow.db --out $OUT > /tmp/nd_reproduce.log 2>&1
git show 1786b8f:experiments/results/paper_pinned/runs.csv > /tmp/intel_runs.csv
$PY -m prompted_explore.analysis.domain_effect --runs-csv /tmp/intel_runs.csv $OUT/runs.csv --methods sac_shaping --out $OUT
$PY -m prompted_explore.analysis.stats --runs-csv $OUT/runs.csv --pairs llm_sac_shaping:sac_shaping llm_sac_ppo_gate:sac_shaping --out $OUT
