# @package _global_
# python -m prompted_explore.train experiment=llm_sac_ppo_gate   (Table I: LLM+SAC + PPO gate)
defaults:
  - override /guidance: window
  - override /shaping: push_first
  - override /gate: ppo
  - override /algo: ppo_gate
