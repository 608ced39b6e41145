# @package _global_
# python -m prompted_explore.train -m sweep=calibration hydra/launcher=joblib hydra.launcher.n_jobs=2
# The learnability calibration (docs/calibration.md): no-LLM variants x 2 seeds at budget=calib, one
# parent MLflow run, in their own store (outputs/calibration/mlflow.db) so Table I never sees them.
# Narrow it with hydra.sweeper.params.calib=c5_shaping,c6_sparse (and seed=...) on the command line.
defaults:
  - override /budget: calib
hydra:
  sweeper:
    params:
      calib: c5_shaping,c8_relobs,c6_sparse,c4_frame_scale,c7_auto,c0_v0,c1_ent,c2_scale,c3_frame
      seed: 0,1
logger:
  tracking_uri: sqlite:///${paths.root}/outputs/calibration/mlflow.db
  gif: false
