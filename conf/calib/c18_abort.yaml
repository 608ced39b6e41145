# @package _global_
# python -m prompted_explore.train budget=calib calib=c18_abort seed=0
# c17 (the defaults chosen by c0-c17) with blocked grasps aborted: a grasp whose descent lands on a
# neighbour lifts the open jaw instead of closing on it, so repeated grasps no longer clear a pocket
# (at 0a6226a the trained policies solved 90 % of high scenes with 0-5 % pushes that way)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c18_abort
run_name: calib_c18_abort__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
