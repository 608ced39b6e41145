# @package _global_
# python -m prompted_explore.train budget=calib calib=c5_shaping seed=0
# c4 with Eq. (1) recalibrated (push bonus below a grasp attempt's worth)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
method: sac_shaping
variant: c5_shaping
run_name: calib_c5_shaping__seed${seed}
env:
  action: {frame: target}
  observation: {scaling: affine}
algo:
  ent_coef: "0.01"
