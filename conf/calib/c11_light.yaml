# @package _global_
# python -m prompted_explore.train budget=calib calib=c11_light seed=0
# c5 with every Eq. (1) term an order of magnitude below the task reward (bonus 0.02, grasp 0.005, tax 0.01, time 0.002)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c11_light
run_name: calib_c11_light__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
