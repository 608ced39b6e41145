# @package _global_
# python -m prompted_explore.train -m experiment=llm_sac_shaping sweep=t_guide_seeds hydra/launcher=joblib hydra.launcher.n_jobs=2
# The guidance-window study: 6 windows x 5 seeds (t_guide 0 = no guidance), one parent MLflow run, for one guide
# (experiment=llm_sac_shaping or heuristic_sac_shaping). make reproduce-table PARTS=window plans from this grid.
hydra:
  sweeper:
    params:
      guidance.t_guide: 0,1000,2500,5000,10000,20000
      seed: 0,1,2,3,4
# each job's folder (hydra.sweep.subdir = run_name) and MLflow run name carry the window too: jobs of one
# seed must not share outputs/multirun/.../<run_name>/ (checkpoints, proposal records)
run_name: ${method}__tguide${guidance.t_guide}__seed${seed}
