# PushGrasp-v0 as calibrated up to 96a2ef0 (Table I in experiments/results/archive/paper_offset_abort/): blocked
# grasps abort, pushes start at x, y offsets of +-12 cm from the target with a world direction. A random
# push head clears a high pocket in 1.2 % of tries (4.2 % with the polar default), and SAC + shaping did
# not learn the clearing push within 30,000 steps (docs/calibration.md, c29-c32).
defaults:
  - push_grasp
  - _self_
action:
  push_start: offset
observation:
  sides: false        # no side rows in the observation, as then
