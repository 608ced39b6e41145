"""MLflow helpers. The default store is a SQLite file under the project's output folder; it and the
experiment are created before any run (SQLite breaks on concurrent first use). Telemetry is off."""

from __future__ import annotations

import os
import re
from collections.abc import Mapping
from pathlib import Path

# a key *word* naming a secret: api_key, openai_api_key, hf_token, client_secret — not max_tokens or tokenizer
SECRET_KEY = re.compile(r"(?:^|_)(?:api_?key|token|secret|password)(?:$|_)", re.IGNORECASE)


def import_mlflow():
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    os.environ.setdefault("DO_NOT_TRACK", "true")
    import mlflow

    return mlflow


# MLflow 3's UI opens an experiment on its GenAI (traces) page unless the experiment says it holds
# model-training runs; this is MLflow's own experiment tag for that.
EXPERIMENT_KIND, MODEL_TRAINING = "mlflow.experimentKind", "custom_model_development"


def prepare_store(tracking_uri: str, experiment: str) -> str:
    """Create the SQLite file's folder, the store and the experiment; returns the experiment id.

    A new experiment in a SQLite store keeps its artifacts beside the file (``<folder>/artifacts``),
    not in ``./mlruns`` of whatever directory the command was started from. The experiment is tagged
    as model training (``mlflow.experimentKind``), so the dashboard opens on its runs."""
    mlflow = import_mlflow()
    artifacts = None
    if tracking_uri.startswith("sqlite:///"):
        folder = Path(tracking_uri[len("sqlite:///"):]).resolve().parent
        folder.mkdir(parents=True, exist_ok=True)
        artifacts = (folder / "artifacts").as_uri()
    mlflow.set_tracking_uri(tracking_uri)
    exp = mlflow.get_experiment_by_name(experiment)
    if exp is None:
        try:
            exp_id = mlflow.create_experiment(experiment, artifact_location=artifacts, tags={EXPERIMENT_KIND: MODEL_TRAINING})
        except Exception:  # noqa: BLE001 - another job of the sweep created it first
            exp = mlflow.get_experiment_by_name(experiment)
            if exp is None:
                raise
        else:
            return exp_id
    if exp.tags.get(EXPERIMENT_KIND) != MODEL_TRAINING:  # a store made before the tag
        mlflow.MlflowClient().set_experiment_tag(exp.experiment_id, EXPERIMENT_KIND, MODEL_TRAINING)
    return exp.experiment_id


PROJECT_ROOT = Path(__file__).resolve().parents[3]


def configured_tracking_uri(root: Path = PROJECT_ROOT) -> str:
    """The default store, as ``logger.tracking_uri`` of conf/logger/mlflow.yaml names it (the one place
    it is spelled) with ``paths.root`` = ``root``: what the analysis commands and make targets read."""
    from omegaconf import OmegaConf

    cfg = OmegaConf.create({"paths": {"root": str(root)}, "logger": OmegaConf.load(PROJECT_ROOT / "conf" / "logger" / "mlflow.yaml")})
    return str(cfg.logger.tracking_uri)


def flatten(cfg: Mapping, prefix: str = "") -> dict[str, str]:
    """Nested config -> {'a.b.c': value}, secrets masked (any key naming a key/token/secret).

    ``*_env`` keys name environment variables, never values, and are kept."""
    out: dict[str, str] = {}
    for k, v in cfg.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(flatten(v, key + "."))
        elif SECRET_KEY.search(str(k)) and not str(k).endswith("_env") and v not in (None, ""):
            out[key] = "***"
        else:
            out[key] = str(v)[:500]
    return out


if __name__ == "__main__":  # `python -m prompted_explore.tracking.mlflow_store`: print the default store's URI
    print(configured_tracking_uri())
