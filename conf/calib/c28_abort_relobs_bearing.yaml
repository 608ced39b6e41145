# @package _global_
# python -m prompted_explore.train budget=calib calib=c28_abort_relobs_bearing seed=0
# c24 (clutter relative to the target) with the push direction measured from the bearing to the target (c21): both halves of a clearing push in the frame the action is measured in
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c28_abort_relobs_bearing
run_name: calib_c28_abort_relobs_bearing__seed${seed}
env:
  action: {push_start: offset, frame: target, push_direction: bearing}
  observation: {scaling: affine_target, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
