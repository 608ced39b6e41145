# @package _global_
# python -m prompted_explore.train experiment=geometry_sac_shaping   (attribution, issue 25.3: the LLM without ready answers)
# LLM+SAC + shaping with the geometry prompt (conf/prompt/geometry_v1): the scene as geometry and few-shot examples for
# the format, no candidate grasp or push and no rule, so what the model proposes is its own. Validity and use per scene:
# experiments/results/llm_without_candidates/geometry/ (100 % JSON, 37 % validator-pass, ~2.5 s per answer).
defaults:
  - override /guidance: window
  - override /shaping: push_first
  - override /proposer: embedded_geometry
