# @package _global_
# python -m prompted_explore.train budget=calib calib=c35_polar_mix_high seed=0
# c31 (the default) with training occlusion mix weighted to high pockets (low 0.2, medium 0.3, high 0.5; the final evaluation stays one third per level): more of the scenes where SAC + shaping fails
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
variant: c35_polar_mix_high
run_name: calib_c35_polar_mix_high__seed${seed}
env:
  action: {frame: target, push_start: polar}
  observation: {scaling: none, sides: false}
  motion: {blocked_grasp: abort}
  sampler:
    mix: {low: 0.2, medium: 0.3, high: 0.5}
algo:
  ent_coef: "0.01"
  gamma: 0.9
shaping:
  lambda_0: 0.02
  kappa_0: 0.005
  kappa_tax: 0.01
  lambda_time: 0.002
