"""The one typed parameter schema for the two primitives, and the action <-> primitive mapping.

The environment executes it, the validator checks against it and the LLM prompt describes it, so the
names, physical units and ranges live here and nowhere else.

Action vector (``Box(-1, 1, (9,))``)::

    index  0    1        2        3        4          5        6        7              8
    name   u    grasp.x  grasp.y  grasp.z  grasp.yaw  push.x   push.y   push.direction push.length

``u`` is mapped to [0, 1] by ``(a + 1) / 2``; ``u >= 0.5`` selects *grasp*, otherwise *push*, and
only that primitive's head is used. Every parameter head maps affinely from [-1, 1] to its
physical range ``[low, high]``. Values outside [-1, 1] are clipped; NaN or inf raise ``ValueError``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

PrimitiveName = Literal["grasp", "push"]

# Reachable workspace of the tool point on the table (metres, world frame; robot base at the
# origin). Measured: inside it the iiwa keeps the gripper vertical within 3 mm from table height to
# 25 cm above it, for every yaw. Pushes may start a little outside (an 8 cm paddle needs room behind
# a block), where the measured error stays below 6 mm.
WORKSPACE_X = (0.55, 0.75)
WORKSPACE_Y = (-0.20, 0.20)
PUSH_X = (0.53, 0.78)
PUSH_Y = (-0.23, 0.23)


@dataclass(frozen=True)
class ParamSpec:
    name: str
    unit: str
    low: float
    high: float
    description: str

    def to_physical(self, a: float) -> float:
        return self.low + (a + 1.0) * 0.5 * (self.high - self.low)

    def to_normalized(self, v: float) -> float:
        return 2.0 * (v - self.low) / (self.high - self.low) - 1.0


@dataclass(frozen=True)
class PrimitiveSpec:
    name: PrimitiveName
    description: str
    params: tuple[ParamSpec, ...]

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.params)

    def spec(self, name: str) -> ParamSpec:
        for p in self.params:
            if p.name == name:
                return p
        raise KeyError(name)


GRASP = PrimitiveSpec(
    name="grasp",
    description=(
        "Approach from above with the jaw open, descend (stopping on contact), close the jaw, lift. "
        "(x, y) is the jaw centre, z the height of the jaw's contact point above the table, yaw the "
        "world angle of the jaw's closing axis (the fingers close along it)."
    ),
    params=(
        ParamSpec("x", "m", *WORKSPACE_X, "jaw centre, world x"),
        ParamSpec("y", "m", *WORKSPACE_Y, "jaw centre, world y"),
        ParamSpec("z", "m", 0.015, 0.08, "jaw contact point above the table top"),
        ParamSpec("yaw", "rad", -math.pi / 2, math.pi / 2, "closing-axis angle (the jaw is symmetric under pi)"),
    ),
)

PUSH = PrimitiveSpec(
    name="push",
    description=(
        "Lower the closed gripper beside a block so that its leading face (2.5 cm wide) is at (x, y), "
        "move it in a straight line along `direction` for `length` at table height, then lift. The "
        "closed fingers trail 8 cm behind the face along the push direction."
    ),
    params=(
        ParamSpec("x", "m", *PUSH_X, "start of the pusher's leading face, world x"),
        ParamSpec("y", "m", *PUSH_Y, "start of the pusher's leading face, world y"),
        ParamSpec("direction", "rad", -math.pi, math.pi, "push direction, world angle from +x"),
        ParamSpec("length", "m", 0.02, 0.15, "straight-line travel of the pusher"),
    ),
)

PRIMITIVES: dict[str, PrimitiveSpec] = {"grasp": GRASP, "push": PUSH}
ACTION_DIM = 1 + len(GRASP.params) + len(PUSH.params)
GRASP_SLICE = slice(1, 1 + len(GRASP.params))
PUSH_SLICE = slice(1 + len(GRASP.params), ACTION_DIM)


@dataclass(frozen=True)
class Primitive:
    """A fully instantiated primitive in physical units."""

    name: PrimitiveName
    params: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        spec = PRIMITIVES[self.name]
        if set(self.params) != set(spec.names):
            raise ValueError(f"{self.name} needs parameters {spec.names}, got {sorted(self.params)}")

    @property
    def u(self) -> int:
        return 1 if self.name == "grasp" else 0

    def vector(self) -> np.ndarray:
        return np.array([self.params[n] for n in PRIMITIVES[self.name].names], dtype=np.float64)


def check_finite(action: np.ndarray) -> np.ndarray:
    a = np.asarray(action, dtype=np.float64).reshape(-1)
    if a.shape != (ACTION_DIM,):
        raise ValueError(f"action must have {ACTION_DIM} entries, got shape {np.shape(action)}")
    if not np.all(np.isfinite(a)):
        bad = [i for i in range(ACTION_DIM) if not math.isfinite(a[i])]
        raise ValueError(f"action contains NaN or inf at indices {bad}: {a.tolist()}")
    return a


def action_to_primitive(action: np.ndarray) -> Primitive:
    """Map a raw action in [-1, 1]^9 to the primitive it selects, in physical units.

    Out-of-range entries are clipped to [-1, 1] first; NaN/inf raise ``ValueError``.
    """
    a = np.clip(check_finite(action), -1.0, 1.0)
    u = (a[0] + 1.0) / 2.0
    spec, head = (GRASP, a[GRASP_SLICE]) if u >= 0.5 else (PUSH, a[PUSH_SLICE])
    return Primitive(spec.name, {p.name: float(p.to_physical(v)) for p, v in zip(spec.params, head)})


def primitive_to_action(prim: Primitive, other_head: np.ndarray | None = None) -> np.ndarray:
    """Inverse of :func:`action_to_primitive`; the unused head is zeros unless given.

    Physical values outside their range are clipped into it (the mapping is onto the range).
    """
    a = np.zeros(ACTION_DIM, dtype=np.float32)
    spec = PRIMITIVES[prim.name]
    head = np.array([np.clip(p.to_normalized(prim.params[p.name]), -1, 1) for p in spec.params])
    if prim.name == "grasp":
        a[0] = 1.0
        a[GRASP_SLICE] = head
        if other_head is not None:
            a[PUSH_SLICE] = other_head
    else:
        a[0] = -1.0
        a[PUSH_SLICE] = head
        if other_head is not None:
            a[GRASP_SLICE] = other_head
    return a


def schema_dict() -> dict:
    """JSON-ready description of the schema (for prompts, docs and validators)."""
    return {
        name: {
            "u": 1 if name == "grasp" else 0,
            "description": spec.description,
            "params": {
                p.name: {"unit": p.unit, "min": p.low, "max": p.high, "description": p.description}
                for p in spec.params
            },
        }
        for name, spec in PRIMITIVES.items()
    }
