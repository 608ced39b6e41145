# The paper's scale: ~30k env steps, T_guide = 5000 (guidance=window), 200-episode final evaluation.
name: paper
total_steps: 30000
t_guide: 5000         # the paper's guidance window
eval_every: 2500
eval_episodes: 30
final_eval_episodes: 200
checkpoint_every: 2500   # model, replay buffer, schedule and RNG state
eval_scene_files: true
thresholds: [0.5, 0.7, 0.9]
