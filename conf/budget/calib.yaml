# Calibration scale (docs/calibration.md): 10k env steps, a 30-episode evaluation every 2,000 steps,
# a 60-episode final evaluation plus the 36 shipped scenes. No checkpoints: a calibration run is short
# enough to rerun, and the sweep relaunches only what is missing.
name: calib
total_steps: 10000
t_guide: 2000         # guidance window of this budget (heuristic-proposer calibration rows only)
eval_every: 2000
eval_early_every: 0   # no denser early evaluations
eval_early_until: 0
eval_episodes: 30
final_eval_episodes: 60
checkpoint_every: 0
eval_scene_files: true
thresholds: [0.5, 0.7, 0.9]
