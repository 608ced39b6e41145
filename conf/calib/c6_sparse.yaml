# @package _global_
# python -m prompted_explore.train budget=calib calib=c6_sparse seed=0
# c4 with the sparse task reward only (sac_sparse): is there a grasp bias?
defaults:
  - override /guidance: "off"
  - override /shaping: none
variant: c6_sparse
run_name: calib_c6_sparse__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: target}
  observation: {scaling: affine, sides: false}
algo:
  ent_coef: "0.01"
  gamma: 0.95   # the default then
