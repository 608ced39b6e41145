# A sweep on an existing Ray cluster through hydra-ray-launcher (installed by `make install`: the dev
# extra pulls the `ray` extra; alone: pip install '.[ray]'). docs/cluster.md has the whole recipe.
# On a machine that can reach the head node, with this project installed there and on every node:
#   export RAY_ADDRESS=<head-ip>:6379      # the address `ray start --head` printed
#   export RAY_AUTH_TOKEN=<token>          # Ray's token auth (on by default): `ray get-auth-token` on the head
#                                          # (or copy it to ~/.ray/auth_token; RAY_AUTH_MODE=disabled if the head has it)
#   python -m prompted_explore.train -m sweep=method_seeds hydra/launcher=ray \
#       logger.tracking_uri=http://<mlflow-server>:5000
#   (= make sweep-ray TRACKING_URI=http://<mlflow-server>:5000 ARGS="budget=paper")
# Every job logs to that MLflow server (not the SQLite file: the jobs run on other machines) as a child
# of the sweep's parent run. Resources per job: hydra.launcher.ray.remote.num_cpus=4 (and num_gpus=1).
# The whole launcher node, not `defaults: [ray]`: this file shadows the plugin's own `ray` schema, so
# naming it here would include this file in itself (Hydra fails with a RecursionError).
_target_: hydra_plugins.hydra_ray_launcher.ray_launcher.RayLauncher
ray:
  init:
    address: auto              # RAY_ADDRESS, else a cluster started on this machine; none: fail, never start one
    object_store_memory: null  # the launcher adds 75 MB unless the key is set, and ray.init refuses any value
                               # when it attaches to a running cluster
    runtime_env:               # the CPU pin, in every worker's environment from its start: a worker the cluster
      env_vars: ${cpu_pin_env:}  # started may import numpy before the job does (issue 45; core/cpu_pin.worker_env)
  remote:
    num_cpus: 2   # per job: SAC trains on one thread (algo.torch_threads); the embedded LLM uses the other
    max_calls: 1  # a fresh worker process per job (as each submitit job is a process of its own):
                  # nothing of one run (torch, PyBullet, the LLM) stays in the process of the next
