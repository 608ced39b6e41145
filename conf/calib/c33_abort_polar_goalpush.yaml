# @package _global_
# python -m prompted_explore.train budget=calib calib=c33_abort_polar_goalpush seed=0
# c31 with shaping=push_goal (the goal-conditioned push bonus, an extension beside Eq. (1)): once unblocking pushes are reachable, does paying them help?
defaults:
  - override /guidance: "off"
  - override /shaping: push_goal
variant: c33_abort_polar_goalpush
run_name: calib_c33_abort_polar_goalpush__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
