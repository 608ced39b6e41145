# PPO high-level gate over a SAC low-level controller (Sec. III-G): the gate's reward and budget.
# Needs algo=ppo_gate (the PPO hyperparameters); experiment=llm_sac_ppo_gate sets both.
# Budget: with low_level unset, the SAC low level trains first on low_level_fraction of
# budget.total_steps (guided and shaped like the other methods), then the gate trains on the rest,
# so the method's total env steps equal every other method's. With low_level given (a .zip path or
# runs:/<run_id>/model.zip) the gate gets the whole budget and the pretraining is not counted.
name: ppo
enabled: true
k_prog: 0.5              # weight of the potential-based progress term
k_grasp: 0.02            # deters premature grasps
target_grasp_rate: null  # dual ascent holds the episode grasp rate at most at the low level's own rate in
                         # the same states (agents/ppo_gate.py); a number fixes it: 0.5 (ppo_uniform) forced
                         # a push per grasp, 0.9 cost 5.5 points over a low level grasping at 0.97
                         # (docs/calibration.md#the-ppo-gate, no-LLM low levels)
dual_lr: 0.05
lambda_init: 0.0
clearance: 0.04          # normalises Phi (room a finger needs beside the target, m)
mode_prior: 0.9          # the untrained gate picks the low level's own mode with this probability
                         # (agents/ppo_gate.py); null: the uniform start (gate=ppo_uniform)
low_level: null
low_level_fraction: 0.7
