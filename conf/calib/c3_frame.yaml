# @package _global_
# python -m prompted_explore.train budget=calib calib=c3_frame seed=0
# c1 with target-relative action parameters
defaults:
  - override /guidance: "off"
  - override /shaping: push_first_v0
variant: c3_frame
run_name: calib_c3_frame__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
