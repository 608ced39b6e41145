"""The push-grasp task: sparse success reward, workspace penalty and termination.

Success: the target is held by both fingers after a grasp and its lowest point is at least
``success_height`` above the table. Reward is ``success_reward`` then and 0 otherwise, minus
``workspace_penalty`` for every block that leaves the manipulable workspace (once per block). The
episode terminates on success or when the target leaves the manipulable workspace (which includes
falling off the table: it can then never be grasped); it is truncated after ``max_primitives``.
"""

from __future__ import annotations

from dataclasses import dataclass

from prompted_explore.envs.primitive_schema import PUSH_X, PUSH_Y


@dataclass(frozen=True)
class TaskConfig:
    success_height: float  # m, target's lowest point above the table top
    success_reward: float
    workspace_penalty: float  # per block leaving the manipulable workspace
    max_primitives: int  # T_max


@dataclass(frozen=True)
class StepResult:
    reward: float
    success: bool
    terminated: bool
    truncated: bool
    left_workspace: list[int]


class PushGraspTask:
    def __init__(self, config: TaskConfig) -> None:
        self.cfg = config

    def in_workspace(self, x: float, y: float, z: float) -> bool:
        return PUSH_X[0] <= x <= PUSH_X[1] and PUSH_Y[0] <= y <= PUSH_Y[1] and z > -0.02  # the push schema's reach

    def evaluate(
        self,
        held: bool,
        target_lift: float,
        positions: list[tuple[float, float, float]],
        already_out: set[int],
        target_index: int,
        primitives_done: int,
    ) -> StepResult:
        success = bool(held and target_lift >= self.cfg.success_height)
        newly_out = [
            i for i, pos in enumerate(positions) if i not in already_out and not self.in_workspace(*pos)
        ]
        reward = (self.cfg.success_reward if success else 0.0) - self.cfg.workspace_penalty * len(newly_out)
        target_out = target_index in newly_out or target_index in already_out
        terminated = success or target_out
        truncated = not terminated and primitives_done >= self.cfg.max_primitives
        return StepResult(reward, success, terminated, truncated, newly_out)
