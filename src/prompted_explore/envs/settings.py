"""Every knob of ``PushGrasp-v0`` as typed settings, built from ``conf/env/push_grasp.yaml`` plus what a caller changes.

The dataclasses of the modules that use the values (``SimConfig`` in sim.py, ``MotionConfig`` in primitives.py, ...)
have no defaults: the values live once, in the YAML (``core/env_settings``). ``build_env_config`` lays a caller's
groups and shortcuts over those defaults and fails naming any key it does not know, so a typo never trains silently
on a default."""

from __future__ import annotations

from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

from prompted_explore.core.env_settings import default_env_settings
from prompted_explore.envs.action_frame import ActionFrameConfig
from prompted_explore.envs.observation import SCALINGS
from prompted_explore.envs.primitives import MotionConfig
from prompted_explore.envs.robot import RobotConfig
from prompted_explore.envs.scene import OcclusionConfig, SamplerConfig
from prompted_explore.envs.sim import SimConfig
from prompted_explore.envs.task import TaskConfig


@dataclass(frozen=True)
class ObservationConfig:
    scaling: str  # none | affine | affine_target (observation.scale_observation)
    sides: bool   # append the target's side gaps / blocked flags (observation.encode_sides)

    def __post_init__(self) -> None:
        if self.scaling not in SCALINGS:
            raise ValueError(f"observation.scaling must be one of {SCALINGS}, got {self.scaling!r}")


GROUPS: dict[str, type] = {"sim": SimConfig, "robot": RobotConfig, "motion": MotionConfig, "task": TaskConfig,
                           "sampler": SamplerConfig, "occlusion": OcclusionConfig, "action": ActionFrameConfig,
                           "observation": ObservationConfig}
SHORTCUTS = {"max_primitives": ("task", "max_primitives"), "occlusion_mix": ("sampler", "mix")}


@dataclass
class EnvConfig:
    """Every knob of the environment, grouped by the module that uses it."""

    sim: SimConfig
    robot: RobotConfig
    motion: MotionConfig
    task: TaskConfig
    sampler: SamplerConfig
    occlusion: OcclusionConfig
    action: ActionFrameConfig
    observation: ObservationConfig
    scene_files: tuple[str, ...]  # files or directories; when given, episodes draw from them
    render_width: int
    render_height: int


def build_env_config(config: EnvConfig | dict | None = None, overrides: dict | None = None) -> EnvConfig:
    """``config`` (an EnvConfig, or groups as a dict, e.g. a run's ``cfg.env``) over the YAML defaults, then
    ``overrides``: ``group={...}`` or a shortcut (``max_primitives``, ``occlusion_mix``, ``scene_files``,
    ``render_width``, ``render_height``)."""
    if isinstance(config, EnvConfig) and not overrides:
        return config
    settings = default_env_settings()
    for source in (config or {}, overrides or {}):
        if isinstance(source, EnvConfig):
            source = _as_dict(source)
        for key, value in dict(source).items():
            _apply(settings, key, value)
    return _typed(settings)


def _apply(settings: dict, key: str, value: Any) -> None:
    if key in GROUPS and isinstance(value, dict):
        known = {f.name for f in fields(GROUPS[key])}
        unknown = set(value) - known
        if unknown:
            raise ValueError(f"unknown {key} option(s) {sorted(unknown)}; known: {sorted(known)}")
        settings[key].update(value)
    elif key in SHORTCUTS:
        group, name = SHORTCUTS[key]
        settings[group][name] = int(value) if name == "max_primitives" else dict(value)
    elif key == "scene_files":
        settings[key] = [value] if isinstance(value, (str, Path)) else list(value)
    elif key in ("render_width", "render_height"):
        settings[key] = int(value)
    else:
        raise ValueError(f"unknown environment option '{key}'")


def _typed(settings: dict) -> EnvConfig:
    missing = {f.name for f in fields(EnvConfig)} - set(settings)
    if missing:
        raise ValueError(f"environment settings lack {sorted(missing)}")
    groups = {}
    for name, cls in GROUPS.items():
        lacking = sorted({f.name for f in fields(cls)} - set(settings[name]))
        if lacking:
            raise ValueError(f"environment settings lack {name}.{', {name}.'.join(lacking)}".format(name=name))
        groups[name] = cls(**{k: _tuple(v) for k, v in settings[name].items()})
    return EnvConfig(**groups, scene_files=tuple(str(p) for p in settings["scene_files"]),
                     render_width=int(settings["render_width"]), render_height=int(settings["render_height"]))


def _tuple(value: Any) -> Any:
    return tuple(value) if isinstance(value, list) else value


def _as_dict(cfg: EnvConfig) -> dict:
    from dataclasses import asdict

    return asdict(cfg)


def default_env_config() -> EnvConfig:
    """The environment of ``conf/env/push_grasp.yaml``, typed."""
    return build_env_config()
