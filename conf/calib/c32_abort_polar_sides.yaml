# @package _global_
# python -m prompted_explore.train budget=calib calib=c32_abort_polar_sides seed=0
# c31 with the target's side rows in the observation (observation.sides), measured in the frame the polar angle is measured in
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c32_abort_polar_sides
run_name: calib_c32_abort_polar_sides__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: true}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
