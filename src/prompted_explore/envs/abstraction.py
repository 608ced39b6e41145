"""Scene abstraction xi(s): the compact, object-centric description the LLM prompt is built from.

It carries what the paper names — object poses and sizes, gripper state, recent action context — plus
the free gap in front of each side of the target, which is what decides whether a grasp can close.
Everything is plain JSON-ready data in metres and radians.
"""

from __future__ import annotations

import math

from prompted_explore.envs.geometry import wrap_half
from prompted_explore.envs.scene import (
    SIDE_NAMES,
    Block,
    OcclusionConfig,
    blocked_sides,
    default_occlusion,
    free_axes,
    occlusion_level,
    side_gaps,
)


def _r(v: float, nd: int = 3) -> float:
    return round(float(v), nd)


def scene_abstraction(
    blocks: list[Block | None],
    target_index: int,
    tool_position,
    tool_yaw: float,
    opening: float,
    last_actions: list[dict],
    step: int,
    max_steps: int,
    occ: OcclusionConfig | None = None,
) -> dict:
    """``blocks`` holds the live state of every block (None for blocks removed from the table)."""
    occ = occ or default_occlusion()
    target = blocks[target_index]
    present = [(i, b) for i, b in enumerate(blocks) if b is not None]
    others = [b for i, b in present if i != target_index]
    out: dict = {
        "step": step,
        "max_steps": max_steps,
        "gripper": {
            "position": [_r(v) for v in tool_position],
            "yaw": _r(tool_yaw),
            "opening": _r(opening),
        },
        "last_actions": last_actions,
    }
    if target is None:
        out.update({"target": None, "blocks": [], "occlusion": None})
        return out
    gaps = side_gaps(target, others)
    blocked = blocked_sides(target, others, occ)
    axes = free_axes(blocked)
    sides = []
    for k in range(4):
        sides.append(
            {
                "side": SIDE_NAMES[k],
                "normal_yaw": _r(math.remainder(target.yaw + k * math.pi / 2, 2 * math.pi)),
                "gap": _r(gaps[k]),
                "blocked": bool(blocked[k]),
            }
        )
    out["target"] = {
        "id": target_index,
        "position": [_r(target.position[0]), _r(target.position[1])],
        "yaw": _r(target.yaw),
        "size": [_r(s) for s in target.size],
        "sides": sides,
        "free_grasp_yaws": [_r(wrap_half(target.yaw + a * math.pi / 2)) for a in axes],
    }
    out["occlusion"] = occlusion_level(blocked)
    rows = []
    for i, b in present:
        dx, dy = b.position[0] - target.position[0], b.position[1] - target.position[1]
        rows.append(
            {
                "id": i,
                "target": i == target_index,
                "position": [_r(b.position[0]), _r(b.position[1])],
                "yaw": _r(b.yaw),
                "size": [_r(s) for s in b.size],
                "distance_to_target": _r(math.hypot(dx, dy)),
            }
        )
    out["blocks"] = rows
    return out
