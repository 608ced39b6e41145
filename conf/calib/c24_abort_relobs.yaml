# @package _global_
# python -m prompted_explore.train budget=calib calib=c24_abort_relobs seed=0
# c18 with the clutter observed relative to the target (affine_target): a push that clears a pocket is aimed at the neighbours, in the frame the action is measured in
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c24_abort_relobs
run_name: calib_c24_abort_relobs__seed${seed}
env:
  action: {push_start: offset, frame: target}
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
