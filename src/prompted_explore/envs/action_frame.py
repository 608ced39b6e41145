"""Where an action's positions are measured from: the world, or the target block.

The primitive schema (:mod:`primitive_schema`) fixes *what* is executed — grasp(x, y, z, yaw) and
push(x, y, direction, length) in world units. The action frame fixes how the policy's [-1, 1] heads
name those values:

``world`` (the first calibration's setting, kept as ``env=push_grasp_world``)
    every head maps affinely onto its world range (the whole 20 x 40 cm workspace for a grasp).
``target`` (the default)
    grasp x, y are offsets of +-``grasp_radius`` from the target's centre, the grasp yaw is relative
    to the target's yaw (+-pi/2), push x, y are offsets of +-``push_radius`` from the target's
    centre; grasp height, push direction and push length keep their world ranges. A head at 0 means
    "at the target", which is what the object-centric scene abstraction already says to the LLM,
    and what VPG, Xu et al. and MAPLE do when they ground an action on the object.

Offsets are along the world axes. ``push_direction`` says what the push-direction head is measured
from: ``world`` (the world angle, as in the world frame) or ``bearing`` (the deviation, +-pi, from
the bearing of the push start towards the target's centre). With ``bearing`` a head at 0 pushes
straight at the target — a push through a neighbour towards the target, which is how a pocket is
cleared (the heuristic's clearing push has deviation 0) — while every direction stays reachable. A resulting position outside the schema's range is clipped into it, as in the world frame.

``push_start: polar`` (target frame only) places the push around the target instead: angle theta =
target yaw + head * pi (head 0 starts on the target's own +x side, so the per-side rows of
``observation.sides`` name the same sides), distance d from the target's centre over ``polar_distance``,
direction = the bearing back to the target's centre + head * ``polar_deviation``, length as before. A
uniformly random push head clears a closing axis of a high pocket in 4.2 % of tries (25 of 600) against
1.2 % (7 of 600) with offsets and a world direction (``experiments/diagnostics/push_reach.py``): the clearing push —
start behind the neighbour on the side opposite a free one, aimed at the target — is a small patch of
the offset frame's box and a larger share of the polar one. Pushes beyond the deviation band are out of reach: a proposal's push is
projected onto it (clipped), as an offset beyond ``push_radius`` is.
Both directions of the mapping use the same target pose: the env's, at the time of the observation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from prompted_explore.envs.geometry import wrap_half
from prompted_explore.envs.primitive_schema import (
    ACTION_DIM,
    GRASP,
    GRASP_SLICE,
    PUSH,
    PUSH_SLICE,
    Primitive,
    action_to_primitive,
    check_finite,
    primitive_to_action,
)

FrameKind = Literal["world", "target"]
PushDirection = Literal["world", "bearing"]
PushStart = Literal["offset", "polar"]


@dataclass(frozen=True)
class TargetPose:
    x: float
    y: float
    yaw: float


@dataclass(frozen=True)
class ActionFrameConfig:
    frame: FrameKind
    grasp_radius: float  # m: grasp centre offsets from the target's centre
    push_radius: float  # m: push start offsets from the target's centre
    push_direction: PushDirection  # target frame: the direction head is a world angle or a bearing
    push_start: PushStart  # target frame: push start as x, y offsets, or polar around the target
    polar_distance: tuple[float, float]  # m: push-start distance range (polar)
    polar_deviation: float  # rad: direction band around the bearing to the target (polar)

    def __post_init__(self) -> None:
        if self.push_start not in ("offset", "polar"):
            raise ValueError(f"action.push_start must be 'offset' or 'polar', got {self.push_start!r}")
        if self.push_start == "polar" and self.frame != "target":
            raise ValueError("action.push_start=polar places pushes around the target: it needs action.frame=target")
        if self.push_start == "polar" and self.push_direction != "world":
            raise ValueError("action.push_start=polar aims every push at the target already: leave push_direction at world")
        lo, hi = self.polar_distance
        if not 0 <= lo < hi or not 0 < self.polar_deviation <= math.pi:
            raise ValueError("action.polar_distance must be 0 <= low < high and polar_deviation in (0, pi]")
        if self.frame not in ("world", "target"):
            raise ValueError(f"action.frame must be 'world' or 'target', got {self.frame!r}")
        if self.push_direction not in ("world", "bearing"):
            raise ValueError(f"action.push_direction must be 'world' or 'bearing', got {self.push_direction!r}")
        if self.grasp_radius <= 0 or self.push_radius <= 0:
            raise ValueError("action.grasp_radius and action.push_radius must be > 0")


class ActionFrame:
    """Maps raw actions to world primitives and back, in the configured frame."""

    def __init__(self, config: ActionFrameConfig) -> None:
        self.cfg = config

    @property
    def relative(self) -> bool:
        return self.cfg.frame == "target"

    def to_primitive(self, action: np.ndarray, target: TargetPose | None) -> Primitive:
        """The world primitive an action selects (NaN/inf raise ``ValueError``, values are clipped)."""
        if not self.relative or target is None:
            return action_to_primitive(action)
        a = np.clip(check_finite(action), -1.0, 1.0)
        if (a[0] + 1.0) / 2.0 >= 0.5:
            g = a[GRASP_SLICE]
            params = {
                "x": _clip(GRASP, "x", target.x + g[0] * self.cfg.grasp_radius),
                "y": _clip(GRASP, "y", target.y + g[1] * self.cfg.grasp_radius),
                "z": GRASP.spec("z").to_physical(g[2]),
                "yaw": wrap_half(target.yaw + g[3] * math.pi / 2),
            }
            return Primitive("grasp", {k: float(v) for k, v in params.items()})
        q = a[PUSH_SLICE]
        if self.cfg.push_start == "polar":
            return self._polar_push(q, target)
        x = _clip(PUSH, "x", target.x + q[0] * self.cfg.push_radius)
        y = _clip(PUSH, "y", target.y + q[1] * self.cfg.push_radius)
        direction = PUSH.spec("direction").to_physical(q[2])
        if self.cfg.push_direction == "bearing":
            direction = math.remainder(_bearing(x, y, target) + direction, 2 * math.pi)
        params = {"x": x, "y": y, "direction": direction, "length": PUSH.spec("length").to_physical(q[3])}
        return Primitive("push", {k: float(v) for k, v in params.items()})

    def to_action(self, prim: Primitive, target: TargetPose | None, other_head: np.ndarray | None = None) -> np.ndarray:
        """Inverse of :meth:`to_primitive`; values beyond the frame's reach are clipped to [-1, 1]."""
        if not self.relative or target is None:
            return primitive_to_action(prim, other_head)
        a = np.zeros(ACTION_DIM, dtype=np.float32)
        own, other = (GRASP_SLICE, PUSH_SLICE) if prim.name == "grasp" else (PUSH_SLICE, GRASP_SLICE)
        a[0] = 1.0 if prim.name == "grasp" else -1.0
        a[own] = np.clip(self.unclipped_head(prim, target), -1.0, 1.0)
        if other_head is not None:
            a[other] = other_head
        return a

    def unclipped_head(self, prim: Primitive, target: TargetPose) -> list[float]:
        """The primitive's own head in this (target-relative) frame before clipping: a value beyond
        [-1, 1] is a primitive the frame cannot reach (``to_action`` projects it onto the frame's edge)."""
        p = prim.params
        if prim.name == "grasp":
            return [
                (p["x"] - target.x) / self.cfg.grasp_radius,
                (p["y"] - target.y) / self.cfg.grasp_radius,
                GRASP.spec("z").to_normalized(p["z"]),
                wrap_half(p["yaw"] - target.yaw) / (math.pi / 2),
            ]
        if self.cfg.push_start == "polar":
            return self._polar_head(p, target)
        direction = p["direction"]
        if self.cfg.push_direction == "bearing":
            direction = math.remainder(direction - _bearing(p["x"], p["y"], target), 2 * math.pi)
        return [
            (p["x"] - target.x) / self.cfg.push_radius,
            (p["y"] - target.y) / self.cfg.push_radius,
            PUSH.spec("direction").to_normalized(direction),
            PUSH.spec("length").to_normalized(p["length"]),
        ]

    def _polar_push(self, q: np.ndarray, target: TargetPose) -> Primitive:
        """A push head in the polar frame: angle around the target, distance, deviation, length."""
        theta = target.yaw + q[0] * math.pi
        lo, hi = self.cfg.polar_distance
        d = lo + (q[1] + 1.0) / 2.0 * (hi - lo)
        x = _clip(PUSH, "x", target.x + d * math.cos(theta))
        y = _clip(PUSH, "y", target.y + d * math.sin(theta))
        direction = math.remainder(_bearing(x, y, target) + q[2] * self.cfg.polar_deviation, 2 * math.pi)
        params = {"x": x, "y": y, "direction": direction, "length": PUSH.spec("length").to_physical(q[3])}
        return Primitive("push", {k: float(v) for k, v in params.items()})

    def _polar_head(self, p: dict, target: TargetPose) -> list[float]:
        """Inverse of :meth:`_polar_push` (values beyond its reach come out beyond [-1, 1], then clipped)."""
        dx, dy = p["x"] - target.x, p["y"] - target.y
        theta = math.atan2(dy, dx)
        lo, hi = self.cfg.polar_distance
        deviation = math.remainder(p["direction"] - _bearing(p["x"], p["y"], target), 2 * math.pi)
        return [
            math.remainder(theta - target.yaw, 2 * math.pi) / math.pi,
            2.0 * (math.hypot(dx, dy) - lo) / (hi - lo) - 1.0,
            deviation / self.cfg.polar_deviation,
            PUSH.spec("length").to_normalized(p["length"]),
        ]


def _bearing(x: float, y: float, target: TargetPose) -> float:
    """World angle from a push start towards the target's centre (0 when they coincide)."""
    return math.atan2(target.y - y, target.x - x)


def _clip(spec, name: str, value: float) -> float:
    s = spec.spec(name)
    return float(min(max(value, s.low), s.high))
