# The gate as first set up (kept as the named variant; docs/training.md): an untrained PPO gate that
# is uniform over push/grasp and ignores the low level's own mode, and a dual ascent that holds the
# episode grasp rate at 0.5. At paper scale it fell from the low level's 0.93 to 0.03 within 1,000
# gate steps and ended at 44-52 % with a per-episode grasp rate of 0.43-0.51 (0a6226a, seeds 0-2).
#   python -m prompted_explore.train experiment=llm_sac_ppo_gate gate=ppo_uniform
defaults:
  - ppo
  - _self_
name: ppo_uniform
target_grasp_rate: 0.5
mode_prior: null
