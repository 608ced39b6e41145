# @package _global_
# python -m prompted_explore.train budget=calib calib=c2_scale seed=0
# c1 with the affine observation scaling
defaults:
  - override /guidance: "off"
  - override /shaping: push_first_v0
variant: c2_scale
run_name: calib_c2_scale__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: world}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
