# @package _global_
# python -m prompted_explore.train budget=calib calib=c19_abort_sparse seed=0
# c18 with the sparse task reward only: is there a grasp bias, and does it now cost success?
defaults:
  - override /guidance: "off"
  - override /shaping: none
variant: c19_abort_sparse
run_name: calib_c19_abort_sparse__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
