# A sweep as SLURM jobs through hydra-submitit-launcher (installed by `make install`; alone:
# pip install '.[slurm]'). Run it on the login node, with this project installed where the jobs run:
#   python -m prompted_explore.train -m sweep=method_seeds hydra/launcher=slurm \
#       hydra.launcher.partition=<partition> hydra.launcher.account=<account> \
#       logger.tracking_uri=http://<mlflow-server>:5000 hydra.sweep.dir=<shared-fs>/multirun/<name>
#   (= make sweep-slurm TRACKING_URI=http://<mlflow-server>:5000 ARGS="hydra.launcher.partition=<partition>")
# Use an MLflow tracking server, not the SQLite file, when jobs run on several nodes; hydra.sweep.dir
# must be on a file system the nodes share (submitit's pickles and each job's output folder live there).
# hydra/launcher=slurm_local runs the same config as local processes (what the tests exercise).
# docs/cluster.md has the whole recipe. The keys a cluster user edits:
defaults:
  - submitit_slurm
partition: null         # sbatch --partition (the queue); the site's default partition when null
account: null           # sbatch --account, where the site bills jobs to an account
qos: null               # sbatch --qos
timeout_min: 240        # wall-clock limit of one job; a paper-budget run needs hours, see budget/paper.yaml
cpus_per_task: 2        # SAC on one thread (algo.torch_threads) + the embedded LLM on the other
mem_gb: 8
gpus_per_node: null     # CPU-only by default (the torch build is CPU)
tasks_per_node: 1
nodes: 1
array_parallelism: 32   # at most this many jobs of the sweep at once
setup: null             # shell lines before the job, e.g. ["source /path/to/.venv/bin/activate"]
additional_parameters: {}  # any other sbatch option, e.g. {mail-user: me@site, mail-type: END}
max_num_timeout: 0      # resubmissions after a timeout; with resume=auto a resubmitted job continues
                        # its run from the last checkpoint (budget.checkpoint_every)
