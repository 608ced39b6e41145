"""Deterministic, policy-agnostic validator of proposed primitives (the paper's rule-based filter).

Rules, checked in this order (the first that fails is reported): ``finite`` (every parameter is a
finite number), ``range`` (direction, length and yaw within the schema), ``workspace`` (positions
inside the workspace shrunk by the clearance margin; a push's end point too), ``reach`` (planar
distance from the arm's base inside the measured reachable annulus, for the gripper centre at the
start and end of a push), ``height`` (grasp height above the support plane within limits),
``clearance`` (with a scene: a push must not start on top of a block — its leading face must be at
least the margin away from every block's footprint). Rejected proposals are never executed.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from prompted_explore.envs.geometry import to_frame
from prompted_explore.envs.primitive_schema import GRASP, PUSH, PUSH_X, PUSH_Y, WORKSPACE_X, WORKSPACE_Y, Primitive

RULES = ("finite", "range", "workspace", "reach", "height", "clearance")


@dataclass(frozen=True)
class ValidatorConfig:
    margin: float = 0.005  # fixed clearance margin (m)
    grasp_x: tuple[float, float] = WORKSPACE_X
    grasp_y: tuple[float, float] = WORKSPACE_Y
    push_x: tuple[float, float] = PUSH_X
    push_y: tuple[float, float] = PUSH_Y
    reach: tuple[float, float] = (0.48, 0.82)  # planar distance of the gripper centre from the base (m)
    grasp_z: tuple[float, float] = (0.015, 0.08)  # jaw contact height above the support plane (m)
    pusher_trail: float = 0.04  # gripper centre behind a push's leading face (m)


@dataclass(frozen=True)
class Verdict:
    valid: bool
    rule: str | None = None
    message: str = ""


@dataclass
class Validator:
    config: ValidatorConfig = field(default_factory=ValidatorConfig)
    rejections: Counter = field(default_factory=Counter)
    checked: int = 0

    def __call__(self, prim: Primitive, abstraction: dict | None = None) -> Verdict:
        verdict = self.check(prim, abstraction)
        self.checked += 1
        if not verdict.valid:
            self.rejections[verdict.rule] += 1
        return verdict

    def check(self, prim: Primitive, abstraction: dict | None = None) -> Verdict:
        c = self.config
        vals = prim.params
        if not all(isinstance(v, (int, float)) and math.isfinite(v) for v in vals.values()):
            return Verdict(False, "finite", f"non-finite parameter in {vals}")
        if prim.name == "grasp":
            yaw = GRASP.spec("yaw")
            if not yaw.low - 1e-9 <= vals["yaw"] <= yaw.high + 1e-9:
                return Verdict(False, "range", f"yaw {vals['yaw']:.3f} outside [{yaw.low:.3f}, {yaw.high:.3f}]")
            if not self._inside(vals["x"], vals["y"], c.grasp_x, c.grasp_y):
                return Verdict(False, "workspace", f"grasp at ({vals['x']:.3f}, {vals['y']:.3f}) outside the workspace")
            if not self._reachable(vals["x"], vals["y"]):
                return Verdict(False, "reach", f"grasp at ({vals['x']:.3f}, {vals['y']:.3f}) out of reach")
            if not c.grasp_z[0] <= vals["z"] <= c.grasp_z[1]:
                return Verdict(False, "height", f"grasp height {vals['z']:.3f} outside {c.grasp_z}")
            return Verdict(True)
        length = PUSH.spec("length")
        if not length.low - 1e-9 <= vals["length"] <= length.high + 1e-9:
            return Verdict(False, "range", f"push length {vals['length']:.3f} outside [{length.low}, {length.high}]")
        if not -math.pi - 1e-9 <= vals["direction"] <= math.pi + 1e-9:
            return Verdict(False, "range", f"push direction {vals['direction']:.3f} outside [-pi, pi]")
        ux, uy = math.cos(vals["direction"]), math.sin(vals["direction"])
        ex, ey = vals["x"] + vals["length"] * ux, vals["y"] + vals["length"] * uy
        for px, py, what in ((vals["x"], vals["y"], "start"), (ex, ey, "end")):
            if not self._inside(px, py, c.push_x, c.push_y):
                return Verdict(False, "workspace", f"push {what} ({px:.3f}, {py:.3f}) outside the workspace")
        for px, py, what in ((vals["x"], vals["y"], "start"), (ex, ey, "end")):
            if not self._reachable(px - c.pusher_trail * ux, py - c.pusher_trail * uy):
                return Verdict(False, "reach", f"gripper at the push {what} out of reach")
        if abstraction is not None:
            hit = self._on_block(vals["x"], vals["y"], abstraction)
            if hit is not None:
                return Verdict(False, "clearance", f"push starts within {c.margin} m of block {hit}")
        return Verdict(True)

    def _inside(self, x, y, bx, by) -> bool:
        m = self.config.margin
        return bx[0] + m <= x <= bx[1] - m and by[0] + m <= y <= by[1] - m

    def _reachable(self, x, y) -> bool:
        r = math.hypot(x, y)
        return self.config.reach[0] <= r <= self.config.reach[1]

    def _on_block(self, x: float, y: float, abstraction: dict) -> int | None:
        m = self.config.margin
        for b in abstraction.get("blocks", []):
            local = to_frame(np.array([[x, y]]), b["position"][0], b["position"][1], b["yaw"])[0]
            if abs(local[0]) < b["size"][0] / 2 + m and abs(local[1]) < b["size"][1] / 2 + m:
                return int(b["id"])
        return None

    def summary(self) -> dict:
        return {"checked": self.checked, "rejected": sum(self.rejections.values()), "by_rule": dict(self.rejections)}


__all__ = ["RULES", "Validator", "ValidatorConfig", "Verdict"]
