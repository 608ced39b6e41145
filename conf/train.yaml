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
  - eval_set: tuned   # tuned | heldout (the confirmation's, conf/eval_set/)
  - paths: default
  - _self_
  - optional experiment: null
  - optional calib: null   # a calibration variant (conf/calib/, docs/calibration.md)
  - optional sweep: null

method: ${composed_method:}   # derived from guidance, proposer, shaping and gate (run_identity.py); an explicit method= is checked against them
seed: 0
resume: false   # true: continue outputs/runs/<run_name> from its last checkpoint, in the same MLflow run
run_name: ${method}__seed${seed}

hydra:
  callbacks:
    mlflow_sweep:   # a sweep = one parent MLflow run; every job is its child
      _target_: prompted_explore.tracking.sweep.MLflowSweepCallback
  run:
    dir: outputs/runs/${run_name}   # stable per method and seed, so resume=true finds the checkpoint
  sweep:
    dir: outputs/multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${run_name}
