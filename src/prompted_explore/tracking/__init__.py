"""MLflow tracking: store set-up, masked params, batched metrics, SB3 logger bridge."""
