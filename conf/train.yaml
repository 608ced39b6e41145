# python -m prompted_explore.train  (= make train): LLM+SAC+push-first shaping with the embedded LLM.
defaults:
  - train_schema
  - env: push_grasp
  - shaping: push_first
  - guidance: window
  - proposer: embedded
  - gate: none
  - algo: sac
  - budget: quick
  - logger: mlflow
  - paths: default
  - _self_
  - optional experiment: null

method: llm_sac_shaping
seed: 0
run_name: ${method}__seed${seed}
