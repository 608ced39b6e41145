# @package _global_
# python -m prompted_explore.train budget=calib calib=c17_noscale seed=0
# c12 (the chosen base) with observations in metres: does the affine scaling earn its place?
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c17_noscale
run_name: calib_c17_noscale__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
