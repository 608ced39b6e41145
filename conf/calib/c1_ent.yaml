# @package _global_
# python -m prompted_explore.train budget=calib calib=c1_ent seed=0
# c0 with a fixed entropy temperature 0.01 (the reward scale is 1)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first_v0
variant: c1_ent
run_name: calib_c1_ent__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: world}
  observation: {scaling: none, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
