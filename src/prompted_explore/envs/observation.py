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
    [117:133] only with ``observation.sides``: the target's four sides (+x, +y, -x, -y of its own frame),
              rows of 4: free gap in front of the side / 0.2 m (the abstraction's horizon), blocked
              (0/1), cos and sin of the side's outward normal in the world

``decode_observation`` turns a vector back into this structure.

Sides (``observation.sides``): the per-side gaps and blocked flags are what the scene abstraction
gives the LLM (``envs/abstraction.py``) and what decides whether a grasp can close. Without them the
MLP must compute rotated-rectangle clearances from raw block poses before it can tell a pocket from a
free target or which neighbour to push; with them the learner reads the same object-centric summary as
the proposer, so a comparison with and without the LLM is one of proposals, not of information. The
normals are in the world because push offsets are measured along the world axes.

Scaling (``observation.scaling``): ``none`` gives the values above in metres — positions over a 20 x
40 cm workspace then span a few hundredths of the [-5, 5] box and reach the MLP almost unscaled.
``affine`` (the default) maps them by a fixed affine map to about [-1, 1]: x by (x - 0.65) / 0.1,
y by y / 0.2, heights by (z - 0.1) / 0.1 for the tool and z / 0.05 for blocks, sizes by / 0.05; an
absent block row stays all zeros. ``affine_target`` is ``affine`` with every other block's x, y given
relative to the target's (by (x - x_target) / 0.1, (y - y_target) / 0.1): with target-relative
actions the network then reads the clutter in the frame it acts in. A fixed map (not SB3's ``VecNormalize``) keeps the observation a
pure function of the state: the LLM path, checkpoints and evaluation need no running statistics.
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
SIDE_DIM = 4
SIDES_DIM = 4 * SIDE_DIM
SIDES_HORIZON = 0.20  # m: the gap cap of scene.side_gaps
OBS_LOW, OBS_HIGH = -5.0, 5.0
SCALINGS = ("none", "affine", "affine_target")
RELATIVE_SCALE = 0.1  # m: neighbour offsets from the target under affine_target
WORKSPACE_CENTRE_X = 0.65


def _affine_maps() -> tuple[np.ndarray, np.ndarray]:
    """(shift, scale) of the affine scaling: scaled = (obs - shift) / scale where the mask is set."""
    shift, scale = np.zeros(OBS_DIM), np.ones(OBS_DIM)
    shift[0:3], scale[0:3] = (WORKSPACE_CENTRE_X, 0.0, 0.1), (0.1, 0.2, 0.1)
    for i in range(MAX_BLOCKS):
        row = BLOCKS_AT + i * BLOCK_DIM
        shift[row + 2], scale[row + 2 : row + 5] = WORKSPACE_CENTRE_X, (0.1, 0.2, 0.05)
        scale[row + 9 : row + 12] = 0.05
    return shift, scale


_SHIFT, _SCALE = _affine_maps()


def _block_present_mask(obs: np.ndarray) -> np.ndarray:
    """True for entries the affine map touches: the robot's position and the rows of present blocks."""
    mask = np.zeros(OBS_DIM, dtype=bool)
    mask[0:3] = True
    for i in range(MAX_BLOCKS):
        row = BLOCKS_AT + i * BLOCK_DIM
        if obs[row] > 0.5:
            mask[row : row + BLOCK_DIM] = True
    return mask


def scale_observation(obs: np.ndarray, scaling: str) -> np.ndarray:
    """The observation in the configured scaling (``none`` returns it unchanged)."""
    if scaling == "none":
        return obs
    if scaling not in SCALINGS:
        raise ValueError(f"observation.scaling must be one of {SCALINGS}, got {scaling!r}")
    mask = _block_present_mask(obs)
    out = np.where(mask, (obs - _SHIFT) / _SCALE, obs)
    if scaling == "affine_target":
        for row in _neighbour_rows(obs):
            out[row + 2 : row + 4] = (obs[row + 2 : row + 4] - obs[BLOCKS_AT + 2 : BLOCKS_AT + 4]) / RELATIVE_SCALE
    return np.clip(out, OBS_LOW, OBS_HIGH).astype(np.float32)


def _neighbour_rows(obs: np.ndarray) -> list[int]:
    """Start indices of the present block rows other than the target's (row 0)."""
    if obs[BLOCKS_AT] < 0.5:
        return []
    return [BLOCKS_AT + i * BLOCK_DIM for i in range(1, MAX_BLOCKS) if obs[BLOCKS_AT + i * BLOCK_DIM] > 0.5]


def unscale_observation(obs: np.ndarray, scaling: str) -> np.ndarray:
    """Inverse of :func:`scale_observation` (within the [-5, 5] box)."""
    if scaling == "none":
        return np.asarray(obs)
    if scaling not in SCALINGS:
        raise ValueError(f"observation.scaling must be one of {SCALINGS}, got {scaling!r}")
    obs = np.asarray(obs, dtype=np.float64)
    mask = _block_present_mask(obs)
    out = np.where(mask, obs * _SCALE + _SHIFT, obs)
    if scaling == "affine_target":
        for row in _neighbour_rows(obs):
            out[row + 2 : row + 4] = obs[row + 2 : row + 4] * RELATIVE_SCALE + out[BLOCKS_AT + 2 : BLOCKS_AT + 4]
    return out


def observation_dim(sides: bool) -> int:
    """Length of the observation vector: the base layout, plus the side rows when ``sides`` is on."""
    return OBS_DIM + (SIDES_DIM if sides else 0)


def encode_sides(gaps: list[float] | None, blocked: list[bool] | None, target_yaw: float = 0.0) -> np.ndarray:
    """The side rows (``[117:133]``); all zeros when the target is off the table (``gaps`` None)."""
    out = np.zeros(SIDES_DIM, dtype=np.float32)
    if gaps is None or blocked is None:
        return out
    for k in range(4):
        normal = target_yaw + k * math.pi / 2
        out[k * SIDE_DIM : (k + 1) * SIDE_DIM] = (min(gaps[k], SIDES_HORIZON) / SIDES_HORIZON, float(blocked[k]),
                                                  math.cos(normal), math.sin(normal))
    return out


def decode_sides(obs: np.ndarray) -> list[dict]:
    """The side rows of an observation with ``sides`` (empty when the target is gone)."""
    rows = np.asarray(obs, dtype=np.float64)[OBS_DIM : OBS_DIM + SIDES_DIM].reshape(4, SIDE_DIM)
    if not rows.any():
        return []
    return [{"gap": float(r[0] * SIDES_HORIZON), "blocked": bool(r[1] > 0.5), "normal_yaw": math.atan2(r[3], r[2])}
            for r in rows]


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


def decode_observation(obs: np.ndarray, scaling: str = "none") -> dict:
    """Structured scene from an observation vector (inverse of :func:`encode_observation`)."""
    obs = np.asarray(obs, dtype=np.float64)
    if obs.shape not in ((OBS_DIM,), (OBS_DIM + SIDES_DIM,)):
        raise ValueError(f"observation must have shape ({OBS_DIM},) or ({OBS_DIM + SIDES_DIM},) with sides, got {obs.shape}")
    sides = decode_sides(obs) if obs.shape[0] > OBS_DIM else None
    obs = unscale_observation(obs[:OBS_DIM], scaling)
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
    out = {
        "robot": {"tool_position": obs[0:3].tolist(), "yaw": yaw, "opening": float(obs[5])},
        "blocks": blocks,
        "history": history,
        "progress": float(obs[-1]),
    }
    if sides is not None:
        out["sides"] = sides
    return out
