# @package _global_
# python -m prompted_explore.train budget=calib calib=c14_starts2000 seed=0
# c12 (gamma 0.9) with learning_starts 2000 (four times the uniform warm-up data)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c14_starts2000
run_name: calib_c14_starts2000__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.9
  learning_starts: 2000
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
