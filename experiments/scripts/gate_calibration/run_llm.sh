#!/bin/bash
# After the calibration (no LLM): the chosen gate (gate=ppo) and the first setting's (gate=ppo_uniform),
# run once over the LLM+SAC + shaping low levels (0a6226a snapshots at 21,000 steps), same protocol.
cd /work/gatecal
while pgrep -f gatecal_store/run.sh > /dev/null; do sleep 20; done
date -u
for s in 0 1 2; do
  PYTHONPATH=src /work/venv-exp8/bin/python -m prompted_explore.train -m experiment=llm_sac_ppo_gate guidance=off \
    seed=$s gate.low_level=/work/gatecal_store/low/llm_sac_shaping_seed$s.zip budget=paper budget.total_steps=9000 \
    'run_name=llm_low__${method}__${gate.name}__p${gate.mode_prior}__t${gate.target_grasp_rate}__seed${seed}' \
    logger.tracking_uri=sqlite:////work/gatecal_store/mlflow.db logger.progress_bar=false logger.gif=false \
    hydra.sweep.dir=/work/gatecal_store/runs resume=auto gate=ppo,ppo_uniform
done
date -u
