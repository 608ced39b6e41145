# @package _global_
# python -m prompted_explore.train budget=calib calib=c37_polar_utd2 seed=0
# c31 (the default) with two gradient steps per env step (update-to-data ratio 2; c25 on the offset base lost 7 points at 1.5x the wall time)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c37_polar_utd2
run_name: calib_c37_polar_utd2__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
  gradient_steps: 2
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
