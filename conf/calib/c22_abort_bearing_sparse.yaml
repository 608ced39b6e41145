# @package _global_
# python -m prompted_explore.train budget=calib calib=c22_abort_bearing_sparse seed=0
# c19 (sparse reward, blocked grasps aborted) with the push direction measured from the bearing to the target
defaults:
  - override /guidance: "off"
  - override /shaping: none
variant: c22_abort_bearing_sparse
run_name: calib_c22_abort_bearing_sparse__seed${seed}
env:
  action: {push_start: offset, frame: target, push_direction: bearing}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
