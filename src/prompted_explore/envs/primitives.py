"""Execution of the two primitives on the simulated robot, with physical contact phases.

Each primitive: a kinematic jump through free space to a pre-contact pose that is above every block
under the gripper's footprint (checked for penetration), then physics for everything that can touch:
a guarded descent, closing / pushing, and lifting, then the scene settles. All durations are counted
in simulation steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pybullet as p

from prompted_explore.envs.geometry import rect_corners, rects_overlap, wrap_half
from prompted_explore.envs.primitive_schema import Primitive
from prompted_explore.envs.robot import GRIPPER_LINKS, KukaWsg50

BLOCKED_GRASP = ("close", "abort")
PUSHER_HALF = (0.045, 0.018)  # closed fingers' footprint (half extents along / across the jaw axis)


@dataclass(frozen=True)
class MotionConfig:
    """Speeds (m/s), heights (m) and step budgets of the primitives."""

    descend_speed: float
    lift_speed: float
    push_speed: float
    guard_force: float  # N: a descent stops when the gripper presses harder than this
    approach_clearance: float  # fingertips start this far above the highest block below them
    push_height: float  # tool point height during a push (fingertips ~1 cm above the table)
    lift_height: float  # a grasp lifts the tool by this much
    close_steps: int
    release_steps: int
    settle_max_steps: int
    settle_speed: float  # m/s: below it the scene counts as settled
    # What a grasp does when its guarded descent stops on a block above the grasp height: ``close``
    # the jaw there anyway and lift (the first setting: the fingers then drag the blocks they rest on,
    # so repeated grasps clear a pocket without a push), or ``abort`` — lift the open jaw and leave
    # the scene as it was, as a guarded controller does and as a blocked push already does.
    blocked_grasp: str

    def __post_init__(self) -> None:
        if self.blocked_grasp not in BLOCKED_GRASP:
            raise ValueError(f"motion.blocked_grasp must be one of {BLOCKED_GRASP}, got {self.blocked_grasp!r}")


@dataclass
class PrimitiveOutcome:
    """What happened physically; reported in ``info['outcome']``."""

    primitive: str
    descent_blocked: bool = False  # the guarded descent stopped on contact above its target height
    grasp_attempted: bool = False
    grasp_aborted: bool = False  # motion.blocked_grasp=abort: the jaw never closed (descent blocked)
    held: bool = False  # after lifting, both fingers touch the target
    held_other: int | None = None  # index of a non-target block that was lifted instead
    target_lift: float = 0.0  # height of the target's lowest point above the table after lifting (m)
    blocks_moved: list[int] = field(default_factory=list)  # indices displaced by more than 1 cm
    displacement: list[float] = field(default_factory=list)  # planar displacement of every block (m)
    sim_steps: int = 0

    def as_dict(self) -> dict:
        """Plain Python values only: the dict goes into the scene abstraction, which prompts write as JSON
        (a numpy bool from a pose comparison made ``prompt.render_full`` fail on such states)."""
        return {
            "primitive": self.primitive,
            "descent_blocked": bool(self.descent_blocked),
            "grasp_attempted": bool(self.grasp_attempted),
            "grasp_aborted": bool(self.grasp_aborted),
            "held": bool(self.held),
            "held_other": None if self.held_other is None else int(self.held_other),
            "target_lift": round(float(self.target_lift), 4),
            "blocks_moved": [int(i) for i in self.blocks_moved],
            "sim_steps": int(self.sim_steps),
        }


class PrimitiveExecutor:
    """Runs grasp/push on a robot over a set of block bodies."""

    def __init__(self, robot: KukaWsg50, config: MotionConfig) -> None:
        self.robot = robot
        self.sim = robot.sim
        self.cfg = config

    # -- helpers -------------------------------------------------------------------------------
    def _block_states(self, bodies: list[int]) -> list[tuple[np.ndarray, float, float]]:
        """(position, yaw, top height) of each block."""
        out = []
        cid = self.sim.client
        for b in bodies:
            pos, orn = p.getBasePositionAndOrientation(b, physicsClientId=cid)
            yaw = p.getEulerFromQuaternion(orn)[2]
            top = p.getAABB(b, -1, physicsClientId=cid)[1][2]
            out.append((np.array(pos), yaw, top))
        return out

    def _highest_under(self, bodies, sizes, x: float, y: float, yaw: float, half: tuple[float, float]) -> float:
        foot = rect_corners(x, y, half[0], half[1], yaw)
        top = 0.0
        for (pos, byaw, btop), size in zip(self._block_states(bodies), sizes):
            corners = rect_corners(pos[0], pos[1], size[0] / 2, size[1] / 2, byaw)
            if btop > top and rects_overlap(foot, corners):
                top = btop
        return top

    def _penetrating(self, bodies) -> bool:
        cid = self.sim.client
        for b in bodies:
            for link in GRIPPER_LINKS:
                if p.getClosestPoints(self.robot.body, b, 0.0, link, -1, physicsClientId=cid):
                    return True
        return False

    def _approach(self, bodies, sizes, x, y, z, yaw, finger, half) -> float:
        """Jump kinematically to the pre-contact pose above (x, y); returns its tool height."""
        top = self._highest_under(bodies, sizes, x, y, yaw, half)
        z_pre = max(z, top + self.robot.cfg.tool_above_tips + self.cfg.approach_clearance)
        for _ in range(10):
            self.robot.teleport_tool(np.array([x, y, z_pre]), yaw, finger)
            if not self._penetrating(bodies):
                return z_pre
            z_pre += 0.01  # a tilted block can reach above its AABB estimate: go higher, never through
        return z_pre

    def settle(self, bodies: list[int]) -> int:
        used = 0
        cid = self.sim.client
        while used < self.cfg.settle_max_steps:
            self.sim.step(5)
            used += 5
            moving = False
            for b in bodies:
                lin, ang = p.getBaseVelocity(b, physicsClientId=cid)
                if np.linalg.norm(lin) > self.cfg.settle_speed or np.linalg.norm(ang) > 0.3:
                    moving = True
                    break
            if not moving:
                break
        return used

    # -- primitives ----------------------------------------------------------------------------
    def execute(self, prim: Primitive, bodies: list[int], sizes, target_index: int) -> PrimitiveOutcome:
        start = self.sim.steps
        before = [s[0] for s in self._block_states(bodies)]
        if prim.name == "grasp":
            out = self._grasp(prim, bodies, sizes, target_index)
        else:
            out = self._push(prim, bodies, sizes)
        after = [s[0] for s in self._block_states(bodies)]
        out.displacement = [float(np.linalg.norm((a - b)[:2])) for a, b in zip(after, before)]
        out.blocks_moved = [i for i, d in enumerate(out.displacement) if d > 0.01]
        out.sim_steps = self.sim.steps - start
        return out

    def _grasp(self, prim: Primitive, bodies, sizes, target_index: int) -> PrimitiveOutcome:
        r, c = self.robot, self.cfg
        x, y, z = prim.params["x"], prim.params["y"], prim.params["z"]
        yaw = wrap_half(prim.params["yaw"])
        out = PrimitiveOutcome("grasp", grasp_attempted=True)
        half = (r.open_gap / 2 + 0.03, 0.02)
        z_pre = self._approach(bodies, sizes, x, y, z, yaw, r.cfg.finger_open, half)
        if z_pre > z:
            reached, _ = r.move_tool(np.array([x, y, z]), c.descend_speed, guard_force=c.guard_force)
            out.descent_blocked = bool(not reached and r.tool_pose()[0][2] > z + 0.005)
        if out.descent_blocked and c.blocked_grasp == "abort":
            out.grasp_aborted = True
            r.move_tool(r.tool_pose()[0] + np.array([0.0, 0.0, 0.04]), c.lift_speed)
            self.settle(bodies)
            return out
        r.actuate_fingers(r.cfg.finger_closed, c.close_steps)
        top = r.tool_pose()[0][2]
        r.move_tool(np.array([x, y, min(top + c.lift_height, 0.25)]), c.lift_speed)
        target = bodies[target_index]
        out.held = r.is_holding(target)
        out.target_lift = float(p.getAABB(target, -1, physicsClientId=self.sim.client)[0][2])
        if not out.held:
            for i, b in enumerate(bodies):
                if i != target_index and r.is_holding(b):
                    out.held_other = i
                    break
        return out

    def release(self, bodies) -> None:
        """Open the jaw where it is and let whatever it held drop and settle."""
        self.robot.actuate_fingers(self.robot.cfg.finger_open, self.cfg.release_steps)
        self.settle(bodies)

    def _push(self, prim: Primitive, bodies, sizes) -> PrimitiveOutcome:
        r, c = self.robot, self.cfg
        x, y = prim.params["x"], prim.params["y"]
        direction, length = prim.params["direction"], prim.params["length"]
        # The closed fingers are 8 cm long along the jaw axis and 2.5 cm deep: the jaw axis is laid
        # along the motion, so the pusher is a narrow (2.5 cm) face that fits between blocks, and the
        # parameters (x, y) place that leading face, the gripper centre trailing behind it.
        yaw = wrap_half(direction)
        ux, uy = math.cos(direction), math.sin(direction)
        x, y = x - r.closed_half_span * ux, y - r.closed_half_span * uy
        out = PrimitiveOutcome("push")
        z = c.push_height
        z_pre = self._approach(bodies, sizes, x, y, z, yaw, r.cfg.finger_closed, PUSHER_HALF)
        if z_pre > z:
            reached, _ = r.move_tool(np.array([x, y, z]), c.descend_speed, guard_force=c.guard_force)
            if not reached and r.tool_pose()[0][2] > z + 0.01:
                out.descent_blocked = True  # landed on a block: a real controller aborts the push
        if not out.descent_blocked:
            end = np.array([x + length * ux, y + length * uy, z])
            r.move_tool(end, c.push_speed, max_steps=int(0.2 / c.push_speed / self.sim.config.time_step) + 40)
        here = r.tool_pose()[0]
        r.move_tool(here + np.array([0.0, 0.0, 0.04]), c.lift_speed)
        self.settle(bodies)
        return out
