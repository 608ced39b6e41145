# PushGrasp-v0 as first calibrated (the "hard variant", experiments/results/archive/paper_world_v0/): actions
# in world coordinates over the whole workspace, observations in metres. Pair it with
# shaping=push_first_v0 algo.ent_coef=auto for the v0 setting exactly (docs/calibration.md, row c0_v0).
defaults:
  - push_grasp
  - _self_
action:
  frame: world
  push_start: offset
observation:
  scaling: none
  sides: false        # no side rows in the observation, as then
motion:
  blocked_grasp: close
