"""The one way a script or test composes the training config outside the Hydra app.

``compose_train(overrides)`` is what ``python -m prompted_explore.train <overrides>`` would compose (the
structured-config schemas registered, conf/ of this install, Hydra's global state cleared before and after,
so calls do not leak into each other); ``with_paths`` points a composed config's outputs somewhere else
(a temporary folder in tests and benchmarks) without touching anything that enters the config hash."""

from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig, open_dict

from prompted_explore.core.project import CONF, ROOT
from prompted_explore.run.config_schema import register


def compose_train(overrides: list[str] | tuple[str, ...] = (), hydra_config: bool = False) -> DictConfig:
    """conf/train.yaml with ``overrides``, as the training app composes it (``hydra_config`` keeps the
    ``hydra`` node, e.g. for a sweep's run name)."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    register()
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
            return compose("train", overrides=list(overrides), return_hydra_config=hydra_config)
    finally:
        GlobalHydra.instance().clear()


def with_paths(cfg: DictConfig, output_dir: Path | str, proposal_cache: Path | str | None = None,
               tracking_uri: str | None = None, low_level_snapshots: Path | str | None = None) -> DictConfig:
    """``cfg`` writing into ``output_dir`` (paths and logging are volatile: the config hash stays)."""
    with open_dict(cfg):
        cfg.paths.root = str(ROOT)
        cfg.paths.output_dir = str(output_dir)
        cfg.paths.proposal_cache = None if proposal_cache is None else str(proposal_cache)
        cfg.paths.low_level_snapshots = None if low_level_snapshots is None else str(low_level_snapshots)
        if tracking_uri is not None:
            cfg.logger.tracking_uri = tracking_uri
        if "hydra" in cfg:
            del cfg["hydra"]
    return cfg
