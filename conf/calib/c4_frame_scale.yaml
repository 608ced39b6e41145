# @package _global_
# python -m prompted_explore.train budget=calib calib=c4_frame_scale seed=0
# c1 with target-relative actions and scaled observations
defaults:
  - override /guidance: "off"
  - override /shaping: push_first_v0
variant: c4_frame_scale
run_name: calib_c4_frame_scale__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
