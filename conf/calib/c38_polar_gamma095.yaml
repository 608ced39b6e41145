# @package _global_
# python -m prompted_explore.train budget=calib calib=c38_polar_gamma095 seed=0
# c31 (the default) with gamma 0.95 instead of 0.9 (c11 vs c12 chose 0.9 on the close base, before blocked grasps aborted and pushes were polar)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c38_polar_gamma095
run_name: calib_c38_polar_gamma095__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.95
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
