# @package _global_
# python -m prompted_explore.train experiment=sac_shaping   (Table I: SAC + reward shaping, no LLM)
defaults:
  - override /guidance: "off"
  - override /shaping: push_first
