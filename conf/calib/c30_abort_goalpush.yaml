# @package _global_
# python -m prompted_explore.train budget=calib calib=c30_abort_goalpush seed=0
# c18 with shaping=push_goal (an extension beside Eq. (1)): the push bonus, 0.2, only for a push that
# frees a closing axis of an ungraspable target (Xu et al.'s goal-oriented push reward)
defaults:
  - override /guidance: "off"
  - override /shaping: push_goal
variant: c30_abort_goalpush
run_name: calib_c30_abort_goalpush__seed${seed}
env:
  action: {push_start: offset, frame: target}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
