# @package _global_
# python -m prompted_explore.train budget=calib calib=c39_polar_ent005 seed=0
# c31 (the default) with a fixed temperature of 0.005 instead of 0.01 (0.03 collapsed into pushing on the offset base, c27)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c39_polar_ent005
run_name: calib_c39_polar_ent005__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.005"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
