# @package _global_
# python -m prompted_explore.train budget=calib calib=c15_sparse_g09 seed=0
# c12's learner and env with the sparse task reward only (sac_sparse at the chosen defaults): grasp bias?
defaults:
  - override /guidance: "off"
  - override /shaping: none
variant: c15_sparse_g09
run_name: calib_c15_sparse_g09__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.9
