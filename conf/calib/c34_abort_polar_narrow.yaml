# @package _global_
# python -m prompted_explore.train budget=calib calib=c34_abort_polar_narrow seed=0
# c31 with a narrower polar frame: start 6-12 cm from the target's centre (the heuristic's clearing pushes
# start at 7.6-9.9 cm), direction within +-15 deg of the bearing back to it
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c34_abort_polar_narrow
run_name: calib_c34_abort_polar_narrow__seed${seed}
env:
  action: {frame: target, push_start: polar, polar_distance: [0.06, 0.12], polar_deviation: 0.2618}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
