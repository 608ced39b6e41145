"""The environment's default settings, read from the one file that holds them: ``conf/env/push_grasp.yaml``.

The env's dataclasses (``envs/settings.py``) carry no defaults of their own: a bare ``gymnasium.make("PushGrasp-v0")``,
a Hydra run and a scene-file check all build the environment from this file, so a library user gets the environment
the framework trains on (until 2026-12-17 the dataclasses held the first setting's values while the YAML held the
calibrated ones). Plain dicts only, so the bottom layer needs nothing from ``envs``."""

from __future__ import annotations

import copy
import functools

import yaml

from prompted_explore.core.project import CONF

ENV_DIR = CONF / "env"
DEFAULT_ENV = "push_grasp"
DEFAULT_ENV_FILE = ENV_DIR / f"{DEFAULT_ENV}.yaml"


@functools.cache
def _load(name: str) -> dict:
    path = ENV_DIR / f"{name}.yaml"
    if not path.is_file():
        known = sorted(p.stem for p in ENV_DIR.glob("*.yaml"))
        raise ValueError(f"no environment {name!r} in {ENV_DIR}; known: {known}")
    data = yaml.safe_load(path.read_text())
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping of environment settings")
    bases = [d for d in data.pop("defaults", []) if d != "_self_"]
    if len(bases) > 1 or (bases and not isinstance(bases[0], str)):
        raise ValueError(f"{path}: defaults may name one base environment of conf/env/, got {bases}")
    return _merge(_load(bases[0]), data) if bases else data


def _merge(base: dict, delta: dict) -> dict:
    out = copy.deepcopy(base)
    for key, value in delta.items():
        out[key] = _merge(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
    return out


def default_env_settings() -> dict:
    """A fresh copy of every environment setting in ``conf/env/push_grasp.yaml`` (callers may change it)."""
    return copy.deepcopy(_load(DEFAULT_ENV))


def env_settings(name: str) -> dict:
    """Every setting of a named environment of conf/env/ (``push_grasp_world``: the first setting), its base file's
    values under its own, as Hydra composes ``env=<name>`` (one base, then ``_self_``)."""
    return copy.deepcopy(_load(name))
