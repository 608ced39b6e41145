"""The PushGrasp-v0 environment: simulator, robot, scene, primitives, task and the gymnasium env."""

from prompted_explore.envs.primitive_schema import (
    GRASP,
    PRIMITIVES,
    PUSH,
    Primitive,
    action_to_primitive,
    primitive_to_action,
)

__all__ = ["GRASP", "PUSH", "PRIMITIVES", "Primitive", "action_to_primitive", "primitive_to_action", "PushGraspEnv"]


def __getattr__(name: str):
    if name == "PushGraspEnv":  # lazy: importing the schema must not pull in PyBullet
        from prompted_explore.envs.env import PushGraspEnv

        return PushGraspEnv
    raise AttributeError(name)
