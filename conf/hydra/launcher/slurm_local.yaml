# The SLURM launcher's local twin: submitit's local executor runs each job of the sweep as a process of
# its own on this machine, with the same pickling, the same submitit folder and the same job output
# layout as hydra/launcher=slurm (tests/test_cluster_launchers.py runs it).
#   python -m prompted_explore.train -m experiment=sac_sparse seed=0,1 hydra/launcher=slurm_local
# All jobs start at once: keep a local sweep to as many jobs as the machine has cores to share.
defaults:
  - submitit_local
timeout_min: 240
cpus_per_task: 2
mem_gb: 8
tasks_per_node: 1
nodes: 1
