"""KUKA iiwa with the WSG-50 parallel-jaw gripper from ``pybullet_data`` (kuka_with_gripper2.sdf).

Free-space motion is kinematic (joints are set directly from inverse kinematics) because it is the
slow, uninteresting part; every move that can touch something — descending, closing, pushing,
lifting — is driven by position-controlled motors through the physics engine, and descents are
*guarded*: they stop when the gripper meets a contact force, as a real arm with a force sensor would.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet as p

from prompted_explore.envs.sim import Simulator

ARM_JOINTS = tuple(range(7))
YAW_JOINT = 7  # gripper_to_arm: rotates the gripper about the flange axis
LEFT_FINGER, RIGHT_FINGER = 8, 11
LEFT_TIP, RIGHT_TIP = 10, 13
GRIPPER_LINKS = (7, 8, 9, 10, 11, 12, 13)
FINGER_LINKS = {"left": (8, 9, 10), "right": (11, 12, 13)}
FLANGE_LINK = 6
DOWN = p.getQuaternionFromEuler([0.0, -math.pi, 0.0])
# A rest posture with the elbow up, used as the IK seed so that solutions stay on one branch.
REST_POSE = (0.0, 0.35, 0.0, -1.55, 0.0, 1.25, 0.0)


@dataclass(frozen=True)
class RobotConfig:
    """Gains, forces and speeds of the arm and gripper (SI units)."""

    finger_open: float  # finger joint angle of the open jaw (rad) -> ~8.8 cm between tips
    finger_closed: float
    finger_force: float  # N·m on each finger joint
    tip_force: float
    arm_force: float
    position_gain: float
    max_joint_velocity: float
    tool_above_tips: float  # the tool point sits this far above the fingertip ends
    waypoint_spacing: float  # Cartesian spacing of IK waypoints on physical moves (m)


class KukaWsg50:
    """The arm, its gripper and the geometry needed to place the jaw's tool point precisely."""

    def __init__(self, sim: Simulator, config: RobotConfig) -> None:
        self.sim = sim
        self.cfg = config
        cid = sim.client
        self.cid = cid
        self.body = p.loadSDF("kuka_iiwa/kuka_with_gripper2.sdf", physicsClientId=cid)[0]
        p.resetBasePositionAndOrientation(self.body, [0, 0, 0], [0, 0, 0, 1], physicsClientId=cid)
        for link in (LEFT_TIP, RIGHT_TIP, LEFT_FINGER, RIGHT_FINGER):
            p.changeDynamics(
                self.body, link, lateralFriction=1.2, spinningFriction=0.002, physicsClientId=cid
            )
        self._yaw = 0.0
        self._finger = self.cfg.finger_open
        movable = [
            j for j in range(p.getNumJoints(self.body, physicsClientId=cid))
            if p.getJointInfo(self.body, j, physicsClientId=cid)[2] != p.JOINT_FIXED
        ]
        lower, upper = [], []
        for j in movable:
            info = p.getJointInfo(self.body, j, physicsClientId=cid)
            lo, hi = (info[8], info[9]) if j in ARM_JOINTS else (-10.0, 10.0)
            margin = 0.02 if j in ARM_JOINTS else 0.0
            lower.append(lo + margin)
            upper.append(hi - margin)
        self._lower, self._upper = lower, upper
        self._ranges = [hi - lo for lo, hi in zip(lower, upper)]
        self._rest = list(REST_POSE) + [0.0] * (len(movable) - 7)
        self.tool_offset, self.jaw_opening_table = self._calibrate()

    # -- calibration ---------------------------------------------------------------------------
    def _calibrate(self) -> tuple[np.ndarray, np.ndarray]:
        """Measure where the tool point lies relative to the flange, and the tip gap per finger angle."""
        self._reset_arm(REST_POSE)
        self._set_fingers_kinematic(self.cfg.finger_open)
        self._solve_and_set(np.array([0.55, 0.0, 0.30]), 0.0, tool=False)
        flange = np.array(p.getLinkState(self.body, FLANGE_LINK, physicsClientId=self.cid)[4])
        tip_boxes = [np.array(p.getAABB(self.body, t, physicsClientId=self.cid)) for t in (LEFT_TIP, RIGHT_TIP)]
        lo = np.minimum(tip_boxes[0][0], tip_boxes[1][0])
        hi = np.maximum(tip_boxes[0][1], tip_boxes[1][1])
        tool = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, lo[2] + self.cfg.tool_above_tips])
        offset = tool - flange  # expressed in the world frame at yaw 0, gripper pointing down
        angles = np.linspace(0.0, 0.4, 9)
        gaps = []
        for a in angles:
            self._set_fingers_kinematic(float(a))
            pts = p.getClosestPoints(self.body, self.body, 1.0, LEFT_TIP, RIGHT_TIP, physicsClientId=self.cid)
            gaps.append(max(0.0, pts[0][8]) if pts else 0.0)
        # half-length of the closed fingers along the jaw axis: where a push's leading face is
        self._set_fingers_kinematic(self.cfg.finger_closed)
        boxes = [np.array(p.getAABB(self.body, t, physicsClientId=self.cid)) for t in (LEFT_TIP, RIGHT_TIP)]
        self.closed_half_span = float((max(b[1][0] for b in boxes) - min(b[0][0] for b in boxes)) / 2)
        self._set_fingers_kinematic(self.cfg.finger_open)
        return offset, np.stack([angles, np.array(gaps)])

    def jaw_gap(self, finger_angle: float | None = None) -> float:
        """Distance between the fingertips (m) at a finger angle (default: the current one)."""
        a = self._finger_angle() if finger_angle is None else finger_angle
        return float(np.interp(a, self.jaw_opening_table[0], self.jaw_opening_table[1]))

    @property
    def open_gap(self) -> float:
        return self.jaw_gap(self.cfg.finger_open)

    # -- kinematics ----------------------------------------------------------------------------
    def flange_target(self, tool_pos: np.ndarray, yaw: float) -> np.ndarray:
        return tool_pos - self._rotated_offset(yaw)

    def _rotated_offset(self, yaw: float) -> np.ndarray:
        c, s = math.cos(yaw), math.sin(yaw)
        ox, oy, oz = self.tool_offset
        return np.array([c * ox - s * oy, s * ox + c * oy, oz])

    def _ik(self, flange_pos: np.ndarray, iterations: int = 60) -> list[float]:
        # The null-space form respects the joint limits (the plain form does not, and near the base
        # it returns elbow angles the motors then cannot reach).
        q = p.calculateInverseKinematics(
            self.body,
            FLANGE_LINK,
            flange_pos.tolist(),
            DOWN,
            lowerLimits=self._lower,
            upperLimits=self._upper,
            jointRanges=self._ranges,
            restPoses=self._rest,
            maxNumIterations=iterations,
            residualThreshold=1e-4,
            physicsClientId=self.cid,
        )
        return list(q[:7])

    def _solve_and_set(self, pos: np.ndarray, yaw: float, tool: bool = True) -> float:
        """Kinematically place the tool point (or the flange) at ``pos``; returns the position error."""
        flange = self.flange_target(pos, yaw) if tool else pos
        err = float("inf")
        for _ in range(3):  # IK from the current state converges in a reset or two
            q = self._ik(flange)
            self._reset_arm(q)
            got = np.array(p.getLinkState(self.body, FLANGE_LINK, computeForwardKinematics=True, physicsClientId=self.cid)[4])
            err = float(np.linalg.norm(got - flange))
            if err < 5e-4:
                break
        self._set_yaw_kinematic(yaw)
        return err

    def _reset_arm(self, q) -> None:
        for j, qj in zip(ARM_JOINTS, q):
            p.resetJointState(self.body, j, qj, 0.0, physicsClientId=self.cid)
        self._hold_arm(q)

    def _hold_arm(self, q) -> None:
        p.setJointMotorControlArray(
            self.body,
            list(ARM_JOINTS),
            p.POSITION_CONTROL,
            targetPositions=list(q),
            forces=[self.cfg.arm_force] * 7,
            positionGains=[self.cfg.position_gain] * 7,
            physicsClientId=self.cid,
        )

    def _set_yaw_kinematic(self, yaw: float) -> None:
        # Measured: with the gripper pointing down, joint 7 at angle q puts the jaw's closing axis at
        # world angle -q (mod pi). The public yaw is the closing axis' world angle.
        self._yaw = yaw
        p.resetJointState(self.body, YAW_JOINT, -yaw, 0.0, physicsClientId=self.cid)
        p.setJointMotorControl2(
            self.body, YAW_JOINT, p.POSITION_CONTROL, targetPosition=-yaw, force=self.cfg.arm_force,
            physicsClientId=self.cid,
        )

    def _set_fingers_kinematic(self, angle: float) -> None:
        self._finger = angle
        for j, v in ((LEFT_FINGER, -angle), (RIGHT_FINGER, angle), (LEFT_TIP, 0.0), (RIGHT_TIP, 0.0)):
            p.resetJointState(self.body, j, v, 0.0, physicsClientId=self.cid)
        self._drive_fingers(angle)

    def _drive_fingers(self, angle: float) -> None:
        c = self.cfg
        p.setJointMotorControlArray(
            self.body,
            [LEFT_FINGER, RIGHT_FINGER, LEFT_TIP, RIGHT_TIP],
            p.POSITION_CONTROL,
            targetPositions=[-angle, angle, 0.0, 0.0],
            forces=[c.finger_force, c.finger_force, c.tip_force, c.tip_force],
            physicsClientId=self.cid,
        )

    def _finger_angle(self) -> float:
        left = p.getJointState(self.body, LEFT_FINGER, physicsClientId=self.cid)[0]
        right = p.getJointState(self.body, RIGHT_FINGER, physicsClientId=self.cid)[0]
        return float((right - left) / 2)

    # -- state ---------------------------------------------------------------------------------
    def tool_pose(self) -> tuple[np.ndarray, float]:
        """Tool point position (world, m) and jaw-axis yaw (world, rad)."""
        flange = np.array(p.getLinkState(self.body, FLANGE_LINK, computeForwardKinematics=True, physicsClientId=self.cid)[4])
        yaw = -p.getJointState(self.body, YAW_JOINT, physicsClientId=self.cid)[0]
        return flange + self._rotated_offset(yaw), float(yaw)

    def gripper_opening(self) -> float:
        return self.jaw_gap()

    # -- motions -------------------------------------------------------------------------------
    def home(self, pos: np.ndarray, yaw: float = 0.0, finger: float | None = None) -> None:
        """Kinematic jump to a free-space pose (callers guarantee the path is clear)."""
        self._set_fingers_kinematic(self.cfg.finger_open if finger is None else finger)
        self._solve_and_set(pos, yaw)

    def teleport_tool(self, pos: np.ndarray, yaw: float, finger: float) -> float:
        self._set_fingers_kinematic(finger)
        return self._solve_and_set(pos, yaw)

    def move_tool(
        self,
        target: np.ndarray,
        speed: float,
        guard_force: float | None = None,
        max_steps: int = 400,
        ignore_bodies: tuple[int, ...] = (),
    ) -> tuple[bool, int]:
        """Physically drive the tool point in a straight line to ``target`` at ``speed`` (m/s).

        Returns (reached, sim steps used). With ``guard_force`` the move stops as soon as the gripper
        presses on anything (other than ``ignore_bodies``) harder than that force (N).
        """
        start, _ = self.tool_pose()
        dist = float(np.linalg.norm(target - start))
        dt = self.sim.config.time_step
        n_way = max(1, int(math.ceil(dist / self.cfg.waypoint_spacing)))
        steps_per_way = max(1, int(round(dist / n_way / speed / dt)))
        used = 0
        for i in range(1, n_way + 1):
            way = start + (target - start) * (i / n_way)
            q = self._ik(self.flange_target(way, self._yaw), iterations=15)  # seeded from the last one
            self._hold_arm(q)
            for _ in range(steps_per_way):
                self.sim.step()
                used += 1
                if guard_force is not None and self.contact_force(ignore_bodies) > guard_force:
                    self._freeze()
                    return False, used
                if used >= max_steps:
                    return False, used
        # let the motors converge onto the final waypoint
        for _ in range(4):
            self.sim.step()
            used += 1
            if guard_force is not None and self.contact_force(ignore_bodies) > guard_force:
                self._freeze()
                return False, used
        return True, used

    def _freeze(self) -> None:
        """Hold the arm where it is (stop a guarded move)."""
        q = [p.getJointState(self.body, j, physicsClientId=self.cid)[0] for j in ARM_JOINTS]
        self._hold_arm(q)

    def actuate_fingers(self, angle: float, steps: int) -> None:
        """Drive the fingers towards ``angle`` with limited force for ``steps`` physics steps."""
        self._finger = angle
        self._drive_fingers(angle)
        self.sim.step(steps)

    def contact_force(self, ignore_bodies: tuple[int, ...] = ()) -> float:
        """Total normal force (N) between the gripper and every other body."""
        total = 0.0
        for c in p.getContactPoints(bodyA=self.body, physicsClientId=self.cid):
            if c[3] in GRIPPER_LINKS and c[2] != self.body and c[2] not in ignore_bodies:
                total += c[9]
        return total

    def touching(self, body: int) -> dict[str, bool]:
        """Which finger (left/right) is in contact with ``body``."""
        side = {"left": False, "right": False}
        for c in p.getContactPoints(bodyA=self.body, bodyB=body, physicsClientId=self.cid):
            for name, links in FINGER_LINKS.items():
                if c[3] in links:
                    side[name] = True
        return side

    def is_holding(self, body: int) -> bool:
        side = self.touching(body)
        return side["left"] and side["right"]
