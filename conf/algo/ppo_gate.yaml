# PPO high-level gate over a SAC low level (Table I: LLM+SAC + PPO gate; pair it with gate=ppo).
# The low level is the SAC of algo/sac, unchanged; this adds the gate's PPO hyperparameters, so each
# algorithm's hyperparameters live in one place. The gate's reward terms live in gate/ppo.yaml.
defaults:
  - sac
  - _self_
name: ppo_gate
ppo:
  n_steps: 256
  batch_size: 64
  n_epochs: 10
  learning_rate: 3.0e-4
  ent_coef: 0.01
  net_arch: [64, 64]
