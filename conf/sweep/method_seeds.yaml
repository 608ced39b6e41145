# @package _global_
# python -m prompted_explore.train -m sweep=method_seeds hydra/launcher=joblib hydra.launcher.n_jobs=2
# Table I: the three methods x 5 seeds under one parent MLflow run.
hydra:
  sweeper:
    params:
      +experiment: sac_shaping,llm_sac_shaping,llm_sac_ppo_gate
      seed: 0,1,2,3,4
