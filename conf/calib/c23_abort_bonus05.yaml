# @package _global_
# python -m prompted_explore.train budget=calib calib=c23_abort_bonus05 seed=0
# c18 with the push bonus of c5 (0.05): now that a high pocket needs its push, does a larger bonus pay?
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c23_abort_bonus05
run_name: calib_c23_abort_bonus05__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.05
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
