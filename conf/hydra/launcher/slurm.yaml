# SLURM through hydra-submitit-launcher (pip install '.[slurm]'):
#   python -m prompted_explore.train -m sweep=method_seeds hydra/launcher=slurm logger.tracking_uri=http://<mlflow-server>:5000
# Use an MLflow tracking server, not the SQLite file, when jobs run on several nodes.
defaults:
  - submitit_slurm
timeout_min: 240
cpus_per_task: 2
mem_gb: 8
tasks_per_node: 1
nodes: 1
array_parallelism: 32
