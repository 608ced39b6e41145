"""Config flattening for MLflow params: secrets masked, everything else (token budgets included) kept."""

from prompted_explore.tracking.mlflow_store import flatten


def test_secrets_are_masked_and_token_counts_are_not():
    cfg = {
        "proposer": {"api_key": "sk-123", "api_key_env": "OPENAI_API_KEY", "max_tokens": 64, "hf_token": "hf_x",
                     "embedded": {"n_ctx": 2048}, "tokenizer": "spm"},
        "logger": {"password": "pw-777", "client_secret": "cs-888", "apiKey": "k2-999", "token": ""},
    }
    flat = flatten(cfg)
    for key in ("proposer.api_key", "proposer.hf_token", "logger.password", "logger.client_secret", "logger.apiKey"):
        assert flat[key] == "***", key
    assert flat["proposer.api_key_env"] == "OPENAI_API_KEY"  # names a variable, not its value
    assert flat["proposer.max_tokens"] == "64" and flat["proposer.tokenizer"] == "spm"
    assert flat["proposer.embedded.n_ctx"] == "2048" and flat["logger.token"] == ""
    assert all(v not in str(flat) for v in ("sk-123", "hf_x", "pw-777", "cs-888", "k2-999"))


def test_artifacts_sit_beside_the_sqlite_store_not_in_the_working_directory(tmp_path, monkeypatch):
    import mlflow

    from prompted_explore.tracking.mlflow_store import prepare_store

    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    uri = f"sqlite:///{tmp_path}/store/mlflow.db"
    exp_id = prepare_store(uri, "prompted-explore")
    assert prepare_store(uri, "prompted-explore") == exp_id  # idempotent
    exp = mlflow.MlflowClient(tracking_uri=uri).get_experiment(exp_id)
    assert exp.tags["mlflow.experimentKind"] == "custom_model_development"  # the UI opens on the runs
    note = tmp_path / "note.txt"
    note.write_text("hello")
    with mlflow.start_run(experiment_id=exp_id) as run:
        mlflow.log_artifact(str(note))
    stored = list((tmp_path / "store" / "artifacts").rglob("note.txt"))
    assert len(stored) == 1 and run.info.run_id in str(stored[0])
    assert not (elsewhere / "mlruns").exists()


def test_an_existing_experiment_without_the_kind_tag_gets_it(tmp_path):
    import mlflow

    from prompted_explore.tracking.mlflow_store import prepare_store

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    client = mlflow.MlflowClient(tracking_uri=uri)
    exp_id = client.create_experiment("prompted-explore")  # as stores made before the tag were
    assert "mlflow.experimentKind" not in client.get_experiment(exp_id).tags
    assert prepare_store(uri, "prompted-explore") == exp_id
    assert client.get_experiment(exp_id).tags["mlflow.experimentKind"] == "custom_model_development"


def test_the_default_store_is_named_once_and_the_analysis_reads_it(tmp_path):
    """logger.tracking_uri of conf/logger/mlflow.yaml is the one spelling: the analysis commands'
    default and `make mlflow-ui` read it instead of repeating it."""
    from pathlib import Path

    from prompted_explore.run.config_compose import compose_train
    from prompted_explore.tracking.mlflow_store import PROJECT_ROOT, configured_tracking_uri

    cfg = compose_train([f"paths.root={tmp_path}"])
    assert configured_tracking_uri(tmp_path) == cfg.logger.tracking_uri == f"sqlite:///{tmp_path}/outputs/mlflow.db"
    assert configured_tracking_uri() == f"sqlite:///{PROJECT_ROOT}/outputs/mlflow.db"
    assert Path(PROJECT_ROOT / "conf" / "logger" / "mlflow.yaml").exists()


def test_a_password_inside_a_tracking_uri_never_reaches_params_or_messages():
    from prompted_explore.tracking.mlflow_store import masked_uri

    flat = flatten({"logger": {"tracking_uri": "https://alice:pw-555@mlflow.example:5000", "experiment": "x"}})
    assert flat["logger.tracking_uri"] == "https://***@mlflow.example:5000" and "pw-555" not in str(flat)
    assert masked_uri("logger.tracking_uri=http://u:p@h:1 --out o") == "logger.tracking_uri=http://***@h:1 --out o"
    assert masked_uri("sqlite:////tmp/a@b/mlflow.db") == "sqlite:////tmp/a@b/mlflow.db"  # no user part: unchanged
