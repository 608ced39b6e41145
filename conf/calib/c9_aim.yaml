# @package _global_
# python -m prompted_explore.train budget=calib calib=c9_aim seed=0
# c8 with the push direction measured from the bearing to the target (head 0 = push at the target)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c9_aim
run_name: calib_c9_aim__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target, push_direction: bearing}
  observation: {scaling: affine_target, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
shaping:   # Eq. (1) as recalibrated first (bonus 0.05); the default push_first is now c11_light's
  lambda_0: 0.05
  n_push: 1
  kappa_0: 0.01
  kappa_tax: 0.05
  lambda_time: 0.01
