"""SB3 logger output that forwards scalar records to the active MLflow run in one batched call."""

from __future__ import annotations

from stable_baselines3.common.logger import KVWriter

from prompted_explore.tracking.metric_buffer import BUFFER


class MLflowOutputFormat(KVWriter):
    def __init__(self, step_offset: int = 0) -> None:
        self.step_offset = step_offset  # env steps of an earlier phase (the gate's SAC low level)

    def write(self, key_values: dict, key_excluded: dict, step: int = 0) -> None:
        metrics = {}
        for key, value in key_values.items():
            excluded = key_excluded.get(key)
            if excluded is not None and "mlflow" in excluded:
                continue
            if isinstance(value, (int, float)) and not isinstance(value, bool):
                name = key.replace("train/", "losses/", 1) if key.startswith("train/") and "loss" in key else key
                metrics[name] = float(value)
        if metrics:
            BUFFER.log(metrics, self.step_offset + step)

    def close(self) -> None:
        pass
