# @package _global_
# python -m prompted_explore.train budget=calib calib=c20_abort_heuristic seed=0
# c18 with the geometric heuristic as the proposer in a 2,000-step window (a free stand-in for a good
# LLM; run beside c18, not used to choose anything)
defaults:
  - override /guidance: window
  - override /proposer: heuristic
  - override /shaping: push_first
variant: c20_abort_heuristic
run_name: calib_c20_abort_heuristic__seed${seed}
env:
  action: {push_start: offset, frame: target}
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
