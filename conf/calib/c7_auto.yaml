# @package _global_
# python -m prompted_explore.train budget=calib calib=c7_auto seed=0
# c5 with SAC's automatic temperature again: does the fixed one still matter?
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
method: sac_shaping
variant: c7_auto
run_name: calib_c7_auto__seed${seed}
env:
  action: {frame: target}
  observation: {scaling: affine}
algo:
  ent_coef: "auto"
