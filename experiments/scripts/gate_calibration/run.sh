#!/bin/bash
# Gate calibration without the LLM rows: the gate phase (9,000 env steps, PPO rounds them up to whole
# rollouts) over the no-LLM SAC + shaping low levels of the paper-scale runs (0a6226a, snapshot at 21,000 steps).
cd /work/gatecal
run() {  # $1 seed, rest: overrides
  s=$1; shift
  PYTHONPATH=src /work/venv-exp8/bin/python -m prompted_explore.train -m experiment=llm_sac_ppo_gate guidance=off \
    seed=$s gate.low_level=/work/gatecal_store/low/sac_shaping_seed$s.zip budget=paper budget.total_steps=9000 \
    'run_name=${method}__${gate.name}__p${gate.mode_prior}__t${gate.target_grasp_rate}__seed${seed}' \
    logger.tracking_uri=sqlite:////work/gatecal_store/mlflow.db logger.progress_bar=false logger.gif=false \
    hydra.sweep.dir=/work/gatecal_store/runs resume=auto "$@"
}
date -u
for s in 0 1 2; do run $s gate=ppo_uniform,ppo; done
run 0 gate=ppo gate.mode_prior=null
run 0 gate=ppo_uniform gate.mode_prior=0.9
date -u
