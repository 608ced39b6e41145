# @package _global_
# python -m prompted_explore.train budget=calib calib=c16_heuristic seed=0
# c12 with the geometric heuristic as the proposer in a 2,000-step window (a free stand-in for a good LLM)
defaults:
  - override /guidance: window
  - override /proposer: heuristic
  - override /shaping: push_first
variant: c16_heuristic
run_name: calib_c16_heuristic__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
