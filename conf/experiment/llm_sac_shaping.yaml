# @package _global_
# python -m prompted_explore.train experiment=llm_sac_shaping   (Table I: LLM+SAC + reward shaping)
defaults:
  - override /guidance: window
  - override /shaping: push_first
