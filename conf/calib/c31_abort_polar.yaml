# @package _global_
# python -m prompted_explore.train budget=calib calib=c31_abort_polar seed=0
# c18 with pushes placed polar around the target (action.push_start=polar): angle around the target from its +x side, distance 5-15 cm, direction within +-30 deg of the bearing back to it; a random push clears a high pocket in 4.2 % of tries against 1.2 % with offsets (experiments/diagnostics/push_reach.py)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c31_abort_polar
run_name: calib_c31_abort_polar__seed${seed}
env:
  action: {frame: target, push_start: polar}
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
