# @package _global_
# python -m prompted_explore.train budget=calib calib=c12_gamma09 seed=0
# c11 with gamma 0.9 (a needless push then costs 0.1 p)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c12_gamma09
run_name: calib_c12_gamma09__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
