# @package _global_
# python -m prompted_explore.train experiment=random_sac_shaping   (ablation: uniform proposals in the window)
defaults:
  - override /guidance: window
  - override /shaping: push_first
  - override /proposer: random
