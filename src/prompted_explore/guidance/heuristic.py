"""Geometric push-then-grasp rule over the scene abstraction xi(s).

Grasp along a free closing axis when there is one; otherwise push the neighbour that blocks a side
whose opposite side is free, driving it (and the target ahead of it) towards the free side, so the
perpendicular axis comes free. Used as the `heuristic` proposer and as a scripted reference policy.
"""

from __future__ import annotations

import math

import numpy as np

from prompted_explore.envs.geometry import rect_corners
from prompted_explore.envs.primitive_schema import Primitive

GRASP_HEIGHT = 0.025  # jaw contact point above the table: the lower half of a 4-6 cm block
PUSH_STANDOFF = 0.012  # the pusher face starts this far behind the neighbour's back face
TARGET_TRAVEL = 0.085  # how far the target should move out of its pocket


def _back_face(abstraction: dict, side: dict) -> float:
    """Distance from the target centre to the far face of the nearest block in front of ``side``."""
    t = abstraction["target"]
    tx, ty = t["position"]
    ang = side["normal_yaw"]
    n = np.array([math.cos(ang), math.sin(ang)])
    tan = np.array([-n[1], n[0]])
    half_face = t["size"][1 if side["side"] in ("+x", "-x") else 0] / 2
    near = t["size"][0 if side["side"] in ("+x", "-x") else 1] / 2 + side["gap"]
    best = None
    for b in abstraction["blocks"]:
        if b["target"]:
            continue
        c = rect_corners(b["position"][0], b["position"][1], b["size"][0] / 2, b["size"][1] / 2, b["yaw"])
        rel = c - np.array([tx, ty])
        along, across = rel @ n, rel @ tan
        if across.max() <= -half_face or across.min() >= half_face or along.max() <= 0:
            continue
        if along.min() <= near + 0.01 and (best is None or along.max() > best):
            best = float(along.max())
    return best if best is not None else near + 0.04


def jaw_yaw(yaw: float) -> float:
    """A parallel jaw closes the same at yaw and yaw + pi: the equivalent yaw in the schema's [-pi/2, pi/2]
    (a side's normal can point anywhere in (-pi, pi], and the validator rejects a yaw outside the range)."""
    return math.remainder(float(yaw), math.pi)


def grasp_candidates(abstraction: dict) -> list[Primitive]:
    """A grasp of the target along each free closing axis (empty when no axis is free)."""
    t = abstraction.get("target")
    if t is None:
        return []
    x, y = t["position"]
    z = min(GRASP_HEIGHT, max(0.015, t["size"][2] / 2))
    return [Primitive("grasp", {"x": x, "y": y, "z": z, "yaw": jaw_yaw(yaw)}) for yaw in t["free_grasp_yaws"]]


def push_candidates(abstraction: dict) -> list[Primitive]:
    """Clearing pushes: for each blocked side whose opposite side is free, drive that side's
    neighbour (and the target ahead of it) towards the free side. Roomiest free side first."""
    t = abstraction.get("target")
    if t is None:
        return []
    x, y = t["position"]
    sides = t["sides"]
    ks = [k for k in range(4) if sides[k]["blocked"] and not sides[(k + 2) % 4]["blocked"]]
    ks.sort(key=lambda i: -sides[(i + 2) % 4]["gap"])
    out = []
    for k in ks:
        back = _back_face(abstraction, sides[k])
        ang = sides[k]["normal_yaw"]
        start = back + PUSH_STANDOFF
        length = float(np.clip(PUSH_STANDOFF + sides[k]["gap"] + TARGET_TRAVEL, 0.02, 0.15))
        out.append(
            Primitive(
                "push",
                {
                    "x": x + start * math.cos(ang),
                    "y": y + start * math.sin(ang),
                    "direction": math.remainder(ang + math.pi, 2 * math.pi),
                    "length": length,
                },
            )
        )
    return out


def fallback_grasp(abstraction: dict) -> Primitive:
    """Boxed in on opposite sides both ways: grasp along the axis with the most room."""
    t = abstraction["target"]
    sides = t["sides"]
    k = int(np.argmax([min(sides[a]["gap"], sides[a + 2]["gap"]) for a in (0, 1)]))
    z = min(GRASP_HEIGHT, max(0.015, t["size"][2] / 2))
    return Primitive("grasp", {"x": t["position"][0], "y": t["position"][1], "z": z, "yaw": jaw_yaw(sides[k]["normal_yaw"])})


def heuristic_primitive(abstraction: dict) -> Primitive | None:
    """The rule's primitive for the current scene, or None when the target is gone."""
    if abstraction.get("target") is None:
        return None
    grasps = grasp_candidates(abstraction)
    if grasps:
        return grasps[0]
    pushes = push_candidates(abstraction)
    return pushes[0] if pushes else fallback_grasp(abstraction)
