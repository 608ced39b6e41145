# @package _global_
# python -m prompted_explore.train budget=calib calib=c26_abort_starts2000 seed=0
# c18 with learning_starts 2,000 instead of 500: more uniform-random primitives (and pushes) in the buffer before the first update
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c26_abort_starts2000
run_name: calib_c26_abort_starts2000__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
  learning_starts: 2000
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
