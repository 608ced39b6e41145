"""SB3 logger output that forwards scalar records to the active MLflow run in one batched call."""

from __future__ import annotations

from stable_baselines3.common.logger import KVWriter

from prompted_explore.tracking.mlflow_store import import_mlflow


class MLflowOutputFormat(KVWriter):
    def write(self, key_values: dict, key_excluded: dict, step: int = 0) -> None:
        mlflow = import_mlflow()
        metrics = {}
        for key, value in key_values.items():
            excluded = key_excluded.get(key)
            if excluded is not None and "mlflow" in excluded:
                continue
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                name = key.replace("train/", "losses/", 1) if key.startswith("train/") and "loss" in key else key
                metrics[name] = float(value)
        if metrics:
            mlflow.log_metrics(metrics, step=step, synchronous=False)

    def close(self) -> None:
        pass
