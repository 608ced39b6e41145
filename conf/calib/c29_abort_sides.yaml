# @package _global_
# python -m prompted_explore.train budget=calib calib=c29_abort_sides seed=0
# c18 with the target's side gaps and blocked flags appended to the observation (observation.sides): the
# learner reads the same per-side summary the LLM's scene abstraction gives, instead of computing clearances from raw poses
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c29_abort_sides
run_name: calib_c29_abort_sides__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: true}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
