# @package _global_
# python -m prompted_explore.train -m sweep=guide_quality budget=paper hydra/launcher=joblib hydra.launcher.n_jobs=2 resume=auto
# How good must a guide be? (issue 46; pre-registered: experiments/protocols/guide_quality.md) The mixture guide at
# five qualities x 5 fresh seeds on the held-out evaluation set. Its unguided pairs (experiment=sac_shaping on the
# same seeds and set) come with it in make reproduce-table PARTS=guide_quality, which plans from this grid.
hydra:
  sweeper:
    params:
      +experiment: mixture_sac_shaping
      seed: 10,11,12,13,14
      proposer.q: 0,0.25,0.5,0.75,1
      eval_set: heldout
