# @package _global_
# python -m prompted_explore.train experiment=sac_sparse   (ablation: plain SAC, sparse reward)
defaults:
  - override /guidance: "off"
  - override /shaping: none
