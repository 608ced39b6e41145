tracking_uri: sqlite:///${paths.root}/outputs/mlflow.db
experiment: prompted-explore
log_every: 100
progress_bar: true
gif: true
