# @package _global_
# python -m prompted_explore.train budget=calib calib=c21_abort_bearing seed=0
# c18 with the push direction measured from the bearing to the target (c9's lever, which did not help
# while pushes were unnecessary): a head at 0 pushes a neighbour straight at the target
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c21_abort_bearing
run_name: calib_c21_abort_bearing__seed${seed}
env:
  action: {push_start: offset, frame: target, push_direction: bearing}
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
