#!/bin/bash
# The chosen gate (gate=ppo: mode prior 0.9, relative dual target), same protocol as run.sh: first over
# the no-LLM SAC + shaping low levels (calibration), then once over the LLM+SAC + shaping ones.
cd /work/gatecal2
run() {  # $1 seed, $2 low-level stem, rest: overrides
  s=$1; low=$2; shift 2
  PYTHONPATH=src /work/venv-exp8/bin/python -m prompted_explore.train -m experiment=llm_sac_ppo_gate guidance=off \
    seed=$s gate.low_level=/work/gatecal_store/low/${low}_seed$s.zip budget=paper budget.total_steps=9000 \
    "run_name=${low}_low__\${method}__\${gate.name}__p\${gate.mode_prior}__t\${gate.target_grasp_rate}__seed\${seed}" \
    logger.tracking_uri=sqlite:////work/gatecal_store/mlflow.db logger.progress_bar=false logger.gif=false \
    hydra.sweep.dir=/work/gatecal_store/runs2 resume=auto budget.eval_early_every=0 "$@"
}
date -u
for s in 0 1 2; do run $s sac_shaping gate=ppo; done
for s in 0 1 2; do run $s llm_sac_shaping gate=ppo; done
date -u
