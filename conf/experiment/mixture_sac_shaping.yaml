# @package _global_
# python -m prompted_explore.train experiment=mixture_sac_shaping proposer.q=0.75   (how good must a guide be? issue 46)
defaults:
  - override /guidance: window
  - override /shaping: push_first
  - override /proposer: mixture
# the guide's quality is in the run's name and folder: runs of one seed at several q never share a checkpoint
run_name: ${method}__q${proposer.q}__seed${seed}
