# The paper's scale: ~30k env steps, T_guide = 5000 (guidance=window), 200-episode final evaluation.
name: paper
total_steps: 30000
t_guide: 5000         # the paper's guidance window
eval_every: 1000      # 30 evals x 30 episodes
eval_early_every: 250 # and every 250 steps up to 5,000 (16 more): at the calibrated defaults both shaping
eval_early_until: 5000  # rows passed 0.7 at the first 1,000-step evaluation (0a6226a), so Fig. 3's
                        # time-to-0.7 was not resolved at 1,000 steps
eval_episodes: 30
final_eval_episodes: 200
checkpoint_every: 2500   # model, replay buffer, schedule and RNG state
eval_scene_files: true
thresholds: [0.5, 0.7, 0.9]
