"""MLflow helpers. The default store is a SQLite file under the project's output folder; it and the
experiment are created before any run (SQLite breaks on concurrent first use). Telemetry is off.

A tracking server (``http(s)://...``, the multi-machine setup, docs/dashboard.md) is checked with one
short request before any work: MLflow's own client retries a refused connection for minutes
(``MLFLOW_HTTP_REQUEST_MAX_RETRIES``, default 7 with exponential backoff), which would look like a hang.
"""

from __future__ import annotations

import logging
import os
import re
import urllib.parse
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path

from prompted_explore.core.project import ROOT

# a key *word* naming a secret: api_key, openai_api_key, hf_token, client_secret — not max_tokens or tokenizer
SECRET_KEY = re.compile(r"(?:^|_)(?:api_?key|token|secret|password)(?:$|_)", re.IGNORECASE)


def import_mlflow():
    os.environ.setdefault("MLFLOW_DISABLE_TELEMETRY", "true")
    os.environ.setdefault("DO_NOT_TRACK", "true")
    import mlflow

    return mlflow


# user:password@ in a URI (a tracking server behind basic auth): never printed, never logged as a param
USERINFO = re.compile(r"(?<=://)[^/@\s]+@")
CHECK_TIMEOUT_S = 5.0


class TrackingServerUnreachable(ConnectionError):
    """The tracking server does not answer at start: nothing has been done yet."""


class TrackingServerLost(RuntimeError):
    """The tracking server stopped answering during a run (see run.context.open_run)."""


def masked_uri(uri: str) -> str:
    return USERINFO.sub("***@", str(uri))


def is_server(uri: str) -> bool:
    return str(uri).startswith(("http://", "https://"))


def server_answers(uri: str, timeout: float = CHECK_TIMEOUT_S) -> str | None:
    """None when the server at ``uri`` answers one HTTP request within ``timeout`` (any status: a 401
    or 404 still is a server), else why not. TLS trouble counts as an answer: MLflow's client has its
    own certificate settings (MLFLOW_TRACKING_INSECURE_TLS, MLFLOW_TRACKING_SERVER_CERT_PATH)."""
    import requests

    parts = urllib.parse.urlsplit(str(uri))
    url = urllib.parse.urlunsplit((parts.scheme, parts.netloc.rsplit("@", 1)[-1], parts.path.rstrip("/") + "/health", "", ""))
    try:
        requests.get(url, timeout=timeout)
    except requests.exceptions.SSLError:
        return None
    except requests.exceptions.RequestException as err:
        return type(err).__name__ if isinstance(err, requests.exceptions.Timeout) else "connection refused or no route"
    return None


def check_reachable(uri: str, timeout: float = CHECK_TIMEOUT_S) -> None:
    """Fail at once, naming the URI, when ``uri`` is a tracking server that does not answer."""
    if not is_server(uri):
        return
    why = server_answers(uri, timeout)
    if why is not None:
        raise TrackingServerUnreachable(
            f"MLflow tracking server {masked_uri(uri)} does not answer ({why} within {timeout:g} s). Start it "
            "(`make mlflow-server` on the machine that holds the store, docs/dashboard.md) or point "
            "logger.tracking_uri / --tracking-uri at one that runs; nothing was started.")


@contextmanager
def short_http(retries: int = 0, timeout_s: int = 5) -> Iterator[None]:
    """MLflow's HTTP retry settings, shortened for the calls made inside (read by MLflow at each request)."""
    keys = {"MLFLOW_HTTP_REQUEST_MAX_RETRIES": str(retries), "MLFLOW_HTTP_REQUEST_TIMEOUT": str(timeout_s)}
    saved = {k: os.environ.get(k) for k in keys}
    os.environ.update(keys)
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


# MLflow's own experiment tag for "this experiment holds model-training runs", which MLflow 3's UI reads
# to open the runs table instead of the GenAI (traces) page. MLflow 3.18's UI build reads it only when
# its "GenAI | Model training" switch is disabled, and it is enabled: there the switch decides
# (``?workflowType=machine_learning`` in the URL, else the browser's last choice, else GenAI), so the
# links this project prints carry that parameter (analysis.dashboard.runs_page_url, docs/dashboard.md).
EXPERIMENT_KIND, MODEL_TRAINING = "mlflow.experimentKind", "custom_model_development"


def prepare_store(tracking_uri: str, experiment: str) -> str:
    """Create the SQLite file's folder, the store and the experiment; returns the experiment id.

    A new experiment in a SQLite store keeps its artifacts beside the file (``<folder>/artifacts``),
    not in ``./mlruns`` of whatever directory the command was started from. The experiment is tagged
    as model training (``mlflow.experimentKind``), so the dashboard opens on its runs. A tracking
    server that does not answer fails here, at once (``check_reachable``)."""
    check_reachable(tracking_uri)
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
    if is_server(tracking_uri) and not exp.artifact_location.startswith(("mlflow-artifacts:", "http", "s3:", "gs:", "wasbs:")):
        logging.getLogger(__name__).warning(
            "experiment %r keeps its artifacts at %s (it was created from the SQLite file): a client on "
            "another machine than the server writes them to its own disk. For runs on several machines "
            "use an experiment created through the server (logger.experiment=<new name>), docs/dashboard.md.",
            experiment, exp.artifact_location)
    return exp.experiment_id


PROJECT_ROOT = ROOT


def configured_tracking_uri(root: Path = PROJECT_ROOT) -> str:
    """The default store, as ``logger.tracking_uri`` of conf/logger/mlflow.yaml names it (the one place
    it is spelled) with ``paths.root`` = ``root``: what the analysis commands and make targets read."""
    from omegaconf import OmegaConf

    cfg = OmegaConf.create({"paths": {"root": str(root)}, "logger": OmegaConf.load(PROJECT_ROOT / "conf" / "logger" / "mlflow.yaml")})
    return str(cfg.logger.tracking_uri)


def flatten(cfg: Mapping, prefix: str = "") -> dict[str, str]:
    """Nested config -> {'a.b.c': value}, secrets masked (any key naming a key/token/secret).

    ``*_env`` keys name environment variables, never values, and are kept; a password inside a URI
    (``https://user:pw@host``) is masked too."""
    out: dict[str, str] = {}
    for k, v in cfg.items():
        key = f"{prefix}{k}"
        if isinstance(v, Mapping):
            out.update(flatten(v, key + "."))
        elif SECRET_KEY.search(str(k)) and not str(k).endswith("_env") and v not in (None, ""):
            out[key] = "***"
        else:
            out[key] = masked_uri(str(v))[:500]
    return out


if __name__ == "__main__":  # `python -m prompted_explore.tracking.mlflow_store`: print the default store's URI
    print(configured_tracking_uri())
