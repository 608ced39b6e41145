"""The first setting (conf/env/push_grasp_world.yaml: world-frame actions, offset pushes, no side rows, blocked grasps
close), in which the env's geometry and physics tests were written; a bare ``PushGraspEnv()`` is
conf/env/push_grasp.yaml (target frame, polar pushes, side rows, blocked grasps abort)."""

from __future__ import annotations

import copy

from prompted_explore.core.env_settings import env_settings

FIRST_SETTING = env_settings("push_grasp_world")


def first_setting(**groups: dict) -> dict:
    """The first setting with some groups' keys changed, e.g. ``first_setting(action={"frame": "target"})``."""
    out = copy.deepcopy(FIRST_SETTING)
    for name, values in groups.items():
        out[name] = {**out[name], **values} if isinstance(values, dict) else values
    return out


def action_config(**changes):
    """The first setting's ActionFrameConfig with ``changes`` (e.g. ``frame="target"``)."""
    from prompted_explore.envs.action_frame import ActionFrameConfig

    values = {k: tuple(v) if isinstance(v, list) else v for k, v in FIRST_SETTING["action"].items()}
    return ActionFrameConfig(**{**values, **changes})
