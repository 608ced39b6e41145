root: ${hydra:runtime.cwd}
output_dir: ${hydra:runtime.output_dir}
# One proposal cache per project, shared by its runs (not per run): the gate's SAC phase asks the LLM
# exactly what llm_sac_shaping of the same seed asked, so when it runs second its window costs no calls.
# null: a cache per run, in its output folder.
proposal_cache: ${paths.root}/outputs/proposal_cache.sqlite
# SAC-phase snapshots shared by the project's runs: the PPO gate's SAC phase is llm_sac_shaping's first
# gate.low_level_fraction of the budget (same seed, same trajectory), so a gate run launched after that
# run has finished starts from its snapshot instead of retraining it (agents/low_level_snapshot.py).
# null: every gate run trains its own SAC phase.
low_level_snapshots: ${paths.root}/outputs/low_level_snapshots
# The scene files the final evaluation adds at budgets with eval_scene_files: the evaluation set's (conf/eval_set/).
eval_scenes: ${paths.root}/${eval_set.scenes}
