# @package _global_
# python -m prompted_explore.train budget=calib calib=c36_polar_tmax15 seed=0
# c31 (the default) with T_max 15 primitives instead of 10 (training and evaluation: a longer episode is a different task, measured as the issue asks, not chosen lightly)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c36_polar_tmax15
run_name: calib_c36_polar_tmax15__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
  task: {max_primitives: 15}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
