# The paper's scale: ~30k env steps, T_guide = 5000 (guidance=window), 200-episode final evaluation.
name: paper
total_steps: 30000
t_guide: 5000         # the paper's guidance window
eval_every: 1000      # fine enough to tell 0.7 at 2k from 5k steps (Fig. 3); 30 evals x 30 episodes
eval_episodes: 30
final_eval_episodes: 200
checkpoint_every: 2500   # model, replay buffer, schedule and RNG state
eval_scene_files: true
thresholds: [0.5, 0.7, 0.9]
