# Smoke-scale run of the whole pipeline (minutes on 2 cores). Not a result.
name: quick
total_steps: 2000
t_guide: 500          # guidance window of this budget (guidance=window)
eval_every: 500
eval_early_every: 0   # no denser early evaluations
eval_early_until: 0
eval_episodes: 15
final_eval_episodes: 30
checkpoint_every: 500   # model, replay buffer, schedule and RNG state
eval_scene_files: false
thresholds: [0.5, 0.7, 0.9]
