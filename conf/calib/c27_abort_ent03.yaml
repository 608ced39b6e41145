# @package _global_
# python -m prompted_explore.train budget=calib calib=c27_abort_ent03 seed=0
# c18 with the fixed temperature 0.03 instead of 0.01: more exploration of the push parameters, still below the task reward
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c27_abort_ent03
run_name: calib_c27_abort_ent03__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.03"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
