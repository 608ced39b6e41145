# PushGrasp-v0 as calibrated at 6bbf7d5 (c31; Table I seeds 0-2 in experiments/results/archive/paper_polar_c31/):
# pushes polar around the target, no side rows in the observation. At paper scale SAC + shaping reached
# 57.2 % (seeds 0-2) against 64.8 % with the side rows (c32, seeds 0-1; docs/calibration.md).
defaults:
  - push_grasp
  - _self_
observation:
  sides: false
