# @package _global_
# python -m prompted_explore.train budget=calib calib=c5_shaping seed=0
# c4 with Eq. (1) recalibrated (push bonus below a grasp attempt's worth)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c5_shaping
run_name: calib_c5_shaping__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
shaping:   # Eq. (1) as recalibrated first (bonus 0.05); the default push_first is now c11_light's
  lambda_0: 0.05
  n_push: 1
  kappa_0: 0.01
  kappa_tax: 0.05
  lambda_time: 0.01
