# @package _global_
# python -m prompted_explore.train budget=calib calib=c10_notax seed=0
# c5 without the grasp tax and the time penalty (kappa_tax 0, w_time 0): the push bonus and grasp cost only
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c10_notax
run_name: calib_c10_notax__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
shaping:   # c5's values without the tax and the time term
  lambda_0: 0.05
  n_push: 1
  kappa_0: 0.01
  kappa_tax: 0.0
  w_time: 0.0
