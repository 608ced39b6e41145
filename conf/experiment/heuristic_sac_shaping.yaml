# @package _global_
# python -m prompted_explore.train experiment=heuristic_sac_shaping   (ablation: a geometric prior instead of the LLM)
defaults:
  - override /guidance: window
  - override /shaping: push_first
  - override /proposer: heuristic
