# @package _global_
# python -m prompted_explore.train budget=calib calib=c13_utd2 seed=0
# c12 (gamma 0.9) with two gradient steps per env step (update-to-data ratio 2)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c13_utd2
run_name: calib_c13_utd2__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.9
  gradient_steps: 2
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
