# @package _global_
# python -m prompted_explore.train experiment=llm_sac_sparse   (ablation: LLM guidance, sparse reward only)
defaults:
  - override /guidance: window
  - override /shaping: none
