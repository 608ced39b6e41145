"""SB3 logger output that forwards scalar records to a run's metric log (``run.recorder.RunRecorder.log``)."""

from __future__ import annotations

from collections.abc import Callable

from stable_baselines3.common.logger import KVWriter

MetricLog = Callable[[dict, int], None]  # (metrics, env step) -> None


class MLflowOutputFormat(KVWriter):
    def __init__(self, log: MetricLog, step_offset: int = 0) -> None:
        self.log = log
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
            self.log(metrics, self.step_offset + step)

    def close(self) -> None:
        pass
