# @package _global_
# python -m prompted_explore.train experiment=mixture_sac_shaping proposer.q=0.75   (how good must a guide be? issue 46)
defaults:
  - override /guidance: window
  - override /shaping: push_first
  - override /proposer: mixture
