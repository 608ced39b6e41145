# @package _global_
# python -m prompted_explore.train -m sweep=calibration hydra/launcher=joblib hydra.launcher.n_jobs=2
# The learnability calibration (docs/calibration.md): no-LLM variants x 2 seeds at budget=calib, one
# parent MLflow run, in their own store (outputs/calibration/mlflow.db) so Table I never sees them.
# Narrow it with calib=c5_shaping,c6_sparse (and seed=...) on the command line.
defaults:
  - override /budget: calib
hydra:
  sweeper:
    params:
      calib: c0_v0,c1_ent,c2_scale,c3_frame,c4_frame_scale,c5_shaping,c6_sparse,c7_auto,c8_relobs,c9_aim,c10_notax,c11_light,c12_gamma09,c13_utd2,c14_starts2000,c15_sparse_g09,c16_heuristic,c17_noscale,c18_abort,c19_abort_sparse,c20_abort_heuristic,c21_abort_bearing,c22_abort_bearing_sparse,c23_abort_bonus05,c24_abort_relobs,c25_abort_utd2,c26_abort_starts2000,c27_abort_ent03,c28_abort_relobs_bearing,c29_abort_sides,c30_abort_goalpush,c31_abort_polar,c32_abort_polar_sides,c33_abort_polar_goalpush,c34_abort_polar_narrow,c35_polar_mix_high,c36_polar_tmax15,c37_polar_utd2,c38_polar_gamma095,c39_polar_ent005
      seed: 0,1
logger:
  tracking_uri: sqlite:///${paths.root}/outputs/calibration/mlflow.db
  gif: false
