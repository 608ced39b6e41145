# An existing Ray cluster through hydra-ray-launcher (pip install '.[ray]'; RAY_ADDRESS set):
#   python -m prompted_explore.train -m sweep=method_seeds hydra/launcher=ray logger.tracking_uri=http://<mlflow-server>:5000
defaults:
  - ray
ray:
  init:
    address: auto
  remote:
    num_cpus: 2
