"""Observation layout: robot state, a fixed-size masked block table, recent actions, progress.

Layout of the flat ``float32`` vector (``OBS_DIM`` = 117)::

    [0:6]     robot: tool x, y, z (m, world), cos(2*yaw), sin(2*yaw) (the jaw is symmetric under pi),
              jaw opening (m)
    [6:102]   8 block rows of 12: present (0/1), is_target (0/1), x, y, z (m), quaternion qx qy qz qw,
              size sx sy sz (m). Row 0 is always the target; the rest keep scene order; absent or
              removed blocks are all-zero rows with present = 0.
    [102:116] the last 2 primitives, most recent first, rows of 7: present, u (1 grasp / 0 push),
              the 4 parameters of that primitive normalised to [-1, 1], outcome flag (grasp held /
              push moved a block)
    [116]     progress: primitives done / T_max

``decode_observation`` turns a vector back into this structure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from prompted_explore.envs.primitive_schema import PRIMITIVES, Primitive

MAX_BLOCKS = 8
ROBOT_DIM = 6
BLOCK_DIM = 12
HISTORY = 2
HISTORY_DIM = 7
OBS_DIM = ROBOT_DIM + MAX_BLOCKS * BLOCK_DIM + HISTORY * HISTORY_DIM + 1
BLOCKS_AT = ROBOT_DIM
HISTORY_AT = BLOCKS_AT + MAX_BLOCKS * BLOCK_DIM
OBS_LOW, OBS_HIGH = -5.0, 5.0


@dataclass(frozen=True)
class ActionRecord:
    primitive: Primitive
    success: bool  # grasp: held; push: moved at least one block


def encode_observation(
    tool_pos: np.ndarray,
    yaw: float,
    opening: float,
    blocks: list[dict | None],
    history: list[ActionRecord],
    progress: float,
) -> np.ndarray:
    """``blocks`` rows: dicts with position (3), orientation (quaternion, 4), size (3), target (bool)."""
    obs = np.zeros(OBS_DIM, dtype=np.float32)
    obs[0:3] = tool_pos
    obs[3] = math.cos(2 * yaw)
    obs[4] = math.sin(2 * yaw)
    obs[5] = opening
    for i, b in enumerate(blocks[:MAX_BLOCKS]):
        if b is None:
            continue
        row = BLOCKS_AT + i * BLOCK_DIM
        obs[row] = 1.0
        obs[row + 1] = 1.0 if b["target"] else 0.0
        obs[row + 2 : row + 5] = b["position"]
        obs[row + 5 : row + 9] = b["orientation"]
        obs[row + 9 : row + 12] = b["size"]
    for k, rec in enumerate(history[:HISTORY]):
        row = HISTORY_AT + k * HISTORY_DIM
        spec = PRIMITIVES[rec.primitive.name]
        obs[row] = 1.0
        obs[row + 1] = rec.primitive.u
        obs[row + 2 : row + 6] = [np.clip(p.to_normalized(rec.primitive.params[p.name]), -1, 1) for p in spec.params]
        obs[row + 6] = 1.0 if rec.success else 0.0
    obs[-1] = progress
    return np.clip(obs, OBS_LOW, OBS_HIGH)


def decode_observation(obs: np.ndarray) -> dict:
    """Structured scene from an observation vector (inverse of :func:`encode_observation`)."""
    obs = np.asarray(obs, dtype=np.float64)
    if obs.shape != (OBS_DIM,):
        raise ValueError(f"observation must have shape ({OBS_DIM},), got {obs.shape}")
    yaw = 0.5 * math.atan2(obs[4], obs[3])
    blocks = []
    for i in range(MAX_BLOCKS):
        row = BLOCKS_AT + i * BLOCK_DIM
        if obs[row] < 0.5:
            continue
        q = obs[row + 5 : row + 9]
        blocks.append(
            {
                "slot": i,
                "target": bool(obs[row + 1] > 0.5),
                "position": obs[row + 2 : row + 5].tolist(),
                "orientation": q.tolist(),
                "yaw": math.atan2(2 * (q[3] * q[2] + q[0] * q[1]), 1 - 2 * (q[1] ** 2 + q[2] ** 2)),
                "size": obs[row + 9 : row + 12].tolist(),
            }
        )
    history = []
    for k in range(HISTORY):
        row = HISTORY_AT + k * HISTORY_DIM
        if obs[row] < 0.5:
            continue
        name = "grasp" if obs[row + 1] > 0.5 else "push"
        spec = PRIMITIVES[name]
        params = {p.name: p.to_physical(float(v)) for p, v in zip(spec.params, obs[row + 2 : row + 6])}
        history.append({"primitive": name, "params": params, "success": bool(obs[row + 6] > 0.5)})
    return {
        "robot": {"tool_position": obs[0:3].tolist(), "yaw": yaw, "opening": float(obs[5])},
        "blocks": blocks,
        "history": history,
        "progress": float(obs[-1]),
    }
