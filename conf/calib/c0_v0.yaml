# @package _global_
# python -m prompted_explore.train budget=calib calib=c0_v0 seed=0
# the first calibration (Table I today): world-frame actions, metres, SAC's automatic temperature, Eq. (1) v0
defaults:
  - override /guidance: "off"
  - override /shaping: push_first_v0
variant: c0_v0
run_name: calib_c0_v0__seed${seed}
env:
  motion: {blocked_grasp: close}
  action: {push_start: offset, frame: world}
  observation: {scaling: none, sides: false}
algo:
  ent_coef: "auto"
  gamma: 0.95   # the default then
