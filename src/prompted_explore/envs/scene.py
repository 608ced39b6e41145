"""Scenes: blocks on the table, occlusion levels, scene files and the seeded scene sampler.

Occlusion is defined geometrically from the jaw. A *side* of the target (one of its four vertical
faces) is **blocked** when some other block's footprint enters the *finger corridor* of that face:
the strip as wide as the face that extends outwards from it by

    clearance = jaw_open_gap / 2 + finger_thickness - target_half_width_along_that_axis,

i.e. the room a finger of the open jaw needs beside the face when the jaw is centred on the target.
A grasp along one closing axis needs both of its opposite sides free. Levels:

* ``low``    — no side blocked: any axis-aligned grasp of the target works.
* ``medium`` — exactly two sides blocked, either opposite (the other axis is free: the grasp must pick
  the right yaw) or adjacent (no free axis: a push is needed).
* ``high``   — three sides blocked, one free: no direct grasp works, whatever the yaw (the neighbours
  are longer than the face so they also cover the corners a diagonal grasp would use). Pushing the
  neighbour opposite the free side drives the target out of the pocket, after which it can be grasped.

Scene file format (YAML or JSON), ``format: prompted-explore/scene-v1``::

    format: prompted-explore/scene-v1
    name: high_000                 # optional
    occlusion: high                # optional; checked against the geometry when given
    blocks:                        # 1..8 blocks, exactly one with target: true
      - name: target               # optional
        size: [0.05, 0.05, 0.05]   # full extents along the block's own x, y, z (m), each 0.01..0.20
        position: [0.65, 0.0]      # x, y on the table (m); a third value (z) is ignored: blocks rest on the table
        yaw: 0.0                   # rad about the vertical axis
        color: [0.9, 0.1, 0.1, 1]  # optional RGBA in [0, 1]
        mass: 0.1                  # optional, kg
        target: true               # optional, default false
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from prompted_explore.core.env_settings import default_env_settings
from prompted_explore.envs.geometry import rect_corners, rects_overlap, to_frame, wrap_angle
from prompted_explore.envs.primitive_schema import WORKSPACE_X, WORKSPACE_Y

OcclusionLevel = Literal["low", "medium", "high"]
LEVELS: tuple[OcclusionLevel, ...] = ("low", "medium", "high")
SCENE_FORMAT = "prompted-explore/scene-v1"
MAX_BLOCKS = 8
# Side k of a block faces the direction yaw + k * pi/2 (0: +x, 1: +y, 2: -x, 3: -y in its own frame).
SIDE_NAMES = ("+x", "+y", "-x", "-y")
TARGET_COLOR = (0.85, 0.12, 0.10, 1.0)
PALETTE = (
    (0.20, 0.45, 0.80, 1.0),
    (0.25, 0.65, 0.30, 1.0),
    (0.95, 0.75, 0.15, 1.0),
    (0.55, 0.35, 0.70, 1.0),
    (0.95, 0.50, 0.15, 1.0),
    (0.30, 0.70, 0.75, 1.0),
    (0.55, 0.55, 0.55, 1.0),
)


class SceneFileError(ValueError):
    """A scene file is malformed; the message names the file and the offending field."""


@dataclass(frozen=True)
class Block:
    size: tuple[float, float, float]
    position: tuple[float, float]
    yaw: float = 0.0
    target: bool = False
    color: tuple[float, float, float, float] = PALETTE[0]
    mass: float = 0.1
    name: str = ""

    def corners(self, inflate: float = 0.0) -> np.ndarray:
        return rect_corners(
            self.position[0], self.position[1], self.size[0] / 2 + inflate, self.size[1] / 2 + inflate, self.yaw
        )


@dataclass(frozen=True)
class Scene:
    blocks: tuple[Block, ...]
    name: str = ""
    occlusion: OcclusionLevel | None = None

    @property
    def target_index(self) -> int:
        return next(i for i, b in enumerate(self.blocks) if b.target)

    @property
    def target(self) -> Block:
        return self.blocks[self.target_index]


@dataclass(frozen=True)
class OcclusionConfig:
    """Jaw geometry that defines "blocked" (metres). ``jaw_open_gap`` matches RobotConfig.finger_open."""

    jaw_open_gap: float
    finger_thickness: float

    def clearance(self, half_width: float) -> float:
        return max(0.0, self.jaw_open_gap / 2 + self.finger_thickness - half_width)


def default_occlusion() -> OcclusionConfig:
    """The jaw geometry of conf/env/push_grasp.yaml: what scene files and bare analyses are judged by."""
    return OcclusionConfig(**default_env_settings()["occlusion"])


# -- occlusion analysis ----------------------------------------------------------------------------
def side_gaps(target: Block, others: list[Block] | tuple[Block, ...], horizon: float = 0.20) -> list[float]:
    """Free distance (m) in front of each side of the target, within the face-wide strip, capped at horizon.

    Uses the neighbour's corner interval along the side normal, so for rotated neighbours the gap is
    a slight under-estimate (conservative).
    """
    tx, ty = target.position
    hx, hy = target.size[0] / 2, target.size[1] / 2
    gaps = [horizon] * 4
    for other in others:
        local = to_frame(other.corners(), tx, ty, target.yaw)
        for k in range(4):
            normal_axis, half_n, half_t = (0, hx, hy) if k % 2 == 0 else (1, hy, hx)
            sign = 1.0 if k < 2 else -1.0
            n = sign * local[:, normal_axis]
            t = local[:, 1 - normal_axis]
            if t.max() <= -half_t or t.min() >= half_t or n.max() <= half_n:
                continue
            gaps[k] = min(gaps[k], max(0.0, float(n.min()) - half_n))
    return gaps


def blocked_sides(target: Block, others, occ: OcclusionConfig | None = None) -> list[bool]:
    occ = occ or default_occlusion()
    gaps = side_gaps(target, others)
    half = (target.size[0] / 2, target.size[1] / 2)
    return [gaps[k] < occ.clearance(half[k % 2]) for k in range(4)]


def occlusion_level(blocked: list[bool]) -> OcclusionLevel:
    """Map blocked sides to a level (see module docstring); four blocked sides count as high."""
    n = sum(blocked)
    if n == 0:
        return "low"
    if n <= 2:
        return "medium"
    return "high"


def free_axes(blocked: list[bool]) -> list[int]:
    """Closing axes (0: target x, 1: target y) whose two opposite sides are both free."""
    return [a for a in (0, 1) if not blocked[a] and not blocked[a + 2]]


def scene_occlusion(scene: Scene, occ: OcclusionConfig | None = None) -> OcclusionLevel:
    t = scene.target_index
    others = [b for i, b in enumerate(scene.blocks) if i != t]
    return occlusion_level(blocked_sides(scene.target, others, occ))


# -- scene files ---------------------------------------------------------------------------------
class _BlockModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = ""
    size: tuple[float, float, float]
    position: tuple[float, float] | tuple[float, float, float]
    yaw: float = 0.0
    color: tuple[float, float, float, float] | None = None
    mass: float = Field(0.1, gt=0.0, le=5.0)
    target: bool = False

    @field_validator("size")
    @classmethod
    def _size(cls, v):
        if not all(0.01 <= s <= 0.20 and math.isfinite(s) for s in v):
            raise ValueError("each extent must be a finite number in [0.01, 0.20] m")
        return v

    @field_validator("position", "yaw")
    @classmethod
    def _finite(cls, v):
        vals = v if isinstance(v, tuple) else (v,)
        if not all(math.isfinite(x) for x in vals):
            raise ValueError("must be finite")
        return v

    @field_validator("color")
    @classmethod
    def _color(cls, v):
        if v is not None and not all(0.0 <= c <= 1.0 for c in v):
            raise ValueError("RGBA components must lie in [0, 1]")
        return v


class _SceneModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    format: Literal["prompted-explore/scene-v1"]
    name: str = ""
    occlusion: OcclusionLevel | None = None
    blocks: list[_BlockModel] = Field(min_length=1, max_length=MAX_BLOCKS)


def scene_from_dict(data: object, source: str = "<scene>") -> Scene:
    """Build a Scene from parsed YAML/JSON, raising SceneFileError that names the bad field."""
    try:
        model = _SceneModel.model_validate(data)
    except ValidationError as err:
        first = err.errors()[0]
        loc = ".".join(str(x) if not isinstance(x, int) else f"[{x}]" for x in first["loc"]).replace(".[", "[")
        raise SceneFileError(f"{source}: field '{loc or '<root>'}': {first['msg']}") from None
    n_target = sum(b.target for b in model.blocks)
    if n_target != 1:
        raise SceneFileError(f"{source}: field 'blocks': exactly one block needs target: true, found {n_target}")
    blocks = []
    clutter = 0
    for i, b in enumerate(model.blocks):
        color = b.color or (TARGET_COLOR if b.target else PALETTE[clutter % len(PALETTE)])
        clutter += 0 if b.target else 1
        blocks.append(
            Block(
                size=tuple(float(s) for s in b.size),
                position=(float(b.position[0]), float(b.position[1])),
                yaw=float(b.yaw),
                target=b.target,
                color=tuple(float(c) for c in color),
                mass=float(b.mass),
                name=b.name or ("target" if b.target else f"block{i}"),
            )
        )
    scene = Scene(blocks=tuple(blocks), name=model.name, occlusion=model.occlusion)
    check_scene(scene, source)
    return scene


def check_scene(scene: Scene, source: str = "<scene>") -> None:
    """Reject scenes the physics cannot start from: blocks off the workspace or interpenetrating."""
    for i, b in enumerate(scene.blocks):
        x, y = b.position
        if not (WORKSPACE_X[0] - 0.1 <= x <= WORKSPACE_X[1] + 0.1 and WORKSPACE_Y[0] - 0.1 <= y <= WORKSPACE_Y[1] + 0.1):
            raise SceneFileError(f"{source}: field 'blocks[{i}].position': {b.position} is off the table workspace")
    for i in range(len(scene.blocks)):
        for j in range(i + 1, len(scene.blocks)):
            if rects_overlap(scene.blocks[i].corners(), scene.blocks[j].corners(), tol=1e-4):
                raise SceneFileError(
                    f"{source}: field 'blocks[{j}].position': block {j} overlaps block {i}"
                )
    if scene.occlusion is not None:
        actual = scene_occlusion(scene)
        if actual != scene.occlusion:
            raise SceneFileError(
                f"{source}: field 'occlusion': declared '{scene.occlusion}' but the geometry gives '{actual}'"
            )


def scene_to_dict(scene: Scene) -> dict:
    return {
        "format": SCENE_FORMAT,
        "name": scene.name,
        "occlusion": scene.occlusion or scene_occlusion(scene),
        "blocks": [
            {
                "name": b.name,
                "size": [round(s, 5) for s in b.size],
                "position": [round(b.position[0], 5), round(b.position[1], 5)],
                "yaw": round(b.yaw, 5),
                "color": [round(c, 3) for c in b.color],
                "mass": b.mass,
                "target": b.target,
            }
            for b in scene.blocks
        ],
    }


def load_scene(path: str | Path) -> Scene:
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as err:
        raise SceneFileError(f"{path}: cannot read: {err}") from None
    try:
        data = json.loads(text) if path.suffix == ".json" else yaml.safe_load(text)
    except (json.JSONDecodeError, yaml.YAMLError) as err:
        raise SceneFileError(f"{path}: not valid {'JSON' if path.suffix == '.json' else 'YAML'}: {err}") from None
    scene = scene_from_dict(data, str(path))
    return scene if scene.name else replace(scene, name=path.stem)


def save_scene(scene: Scene, path: str | Path) -> None:
    path = Path(path)
    data = scene_to_dict(scene)
    text = json.dumps(data, indent=2) if path.suffix == ".json" else yaml.safe_dump(data, sort_keys=False)
    path.write_text(text)


def load_scene_dir(directory: str | Path) -> list[Scene]:
    files = sorted(p for p in Path(directory).rglob("*") if p.suffix in (".yaml", ".yml", ".json"))
    if not files:
        raise SceneFileError(f"{directory}: no scene files (*.yaml, *.yml, *.json)")
    return [load_scene(f) for f in files]


# -- sampling ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SamplerConfig:
    """Ranges of the scene sampler (metres)."""

    target_size: tuple[float, float]
    target_x: tuple[float, float]
    target_y: tuple[float, float]
    neighbour_gap: tuple[float, float]  # face-to-neighbour gap of a blocking block
    neighbour_thickness: tuple[float, float]
    neighbour_overhang: tuple[float, float]  # beyond each end of the face
    block_height: tuple[float, float]
    # Blocking neighbours stand this much taller than the target, so fingers that land on them
    # cannot pinch the target's top instead.
    neighbour_extra_height: tuple[float, float]
    distractors: tuple[int, int]  # extra clutter blocks that do not block the target
    mix: dict


class SceneSampler:
    """Draws scenes of a requested occlusion level from an explicit numpy Generator."""

    def __init__(self, config: SamplerConfig, occlusion: OcclusionConfig) -> None:
        self.cfg = config
        self.occ = occlusion
        total = sum(self.cfg.mix.values())
        if total <= 0 or any(k not in LEVELS for k in self.cfg.mix):
            raise ValueError(f"occlusion mix must weight levels {LEVELS}, got {self.cfg.mix}")

    def sample_level(self, rng: np.random.Generator) -> OcclusionLevel:
        levels = [lv for lv in LEVELS if self.cfg.mix.get(lv, 0) > 0]
        w = np.array([self.cfg.mix[lv] for lv in levels], dtype=float)
        return levels[int(rng.choice(len(levels), p=w / w.sum()))]

    def sample(self, rng: np.random.Generator, level: OcclusionLevel | None = None, name: str = "") -> Scene:
        level = level or self.sample_level(rng)
        for _ in range(200):
            scene = self._try(rng, level, name)
            if scene is not None:
                return scene
        raise RuntimeError(f"could not sample a '{level}' scene in 200 tries")

    def _u(self, rng, lo_hi) -> float:
        return float(rng.uniform(*lo_hi))

    def _try(self, rng: np.random.Generator, level: OcclusionLevel, name: str) -> Scene | None:
        """One draw of a scene of ``level``, or None when it came out as another level or overlapping.
        The draws happen in a fixed order (target, sides, neighbours, distractors): a seed is a scene."""
        target = self._target(rng)
        sides, pushable = self._sides(rng, level)
        blocks = [target]
        self._add_neighbours(rng, blocks, sides, pushable)
        self._add_distractors(rng, blocks, self._escape_lane(target, pushable))
        for i in range(len(blocks)):
            for j in range(i + 1, len(blocks)):
                if rects_overlap(blocks[i].corners(), blocks[j].corners()):
                    return None
        if any(not (WORKSPACE_X[0] - 0.05 <= b.position[0] <= WORKSPACE_X[1] + 0.05) for b in blocks):
            return None
        scene = Scene(tuple(blocks), name, level)
        return scene if scene_occlusion(scene, self.occ) == level else None

    def _target(self, rng: np.random.Generator) -> Block:
        c = self.cfg
        s = self._u(rng, c.target_size)
        h = float(np.clip(s + rng.uniform(-0.005, 0.005), 0.04, 0.06))
        tyaw = float(rng.uniform(-math.pi / 4, math.pi / 4))
        tx, ty = self._u(rng, c.target_x), self._u(rng, c.target_y)
        return Block((s, s, h), (tx, ty), tyaw, True, TARGET_COLOR, 0.1, "target")

    @staticmethod
    def _sides(rng: np.random.Generator, level: OcclusionLevel) -> tuple[list[int], int | None]:
        """The target's blocked sides (0-3, in its frame) and its "pushable" neighbour: the one a
        clearing push drives into the target — in high, the one opposite the free side; in medium with
        adjacent sides, one of the two."""
        if level == "low":
            return [], None
        if level == "medium":
            k = int(rng.integers(4))
            sides = [k, (k + 2) % 4] if rng.random() < 0.5 else [k, (k + 1) % 4]
            return sides, (sides[int(rng.integers(2))] if (sides[1] - sides[0]) % 2 == 1 else None)
        free = int(rng.integers(4))
        return [k for k in range(4) if k != free], (free + 2) % 4

    def _add_neighbours(self, rng: np.random.Generator, blocks: list[Block], sides: list[int],
                        pushable: int | None) -> None:
        """A neighbour on each blocked side. The pushable one must fit between its neighbours, or
        pushing it would drag them along and leave the target boxed in."""
        c, target = self.cfg, blocks[0]
        s, h = target.size[0], target.size[2]
        (tx, ty), tyaw = target.position, target.yaw
        gaps = {k: self._u(rng, c.neighbour_gap) for k in sides}
        for k in sides:
            gap = gaps[k]
            thick = self._u(rng, c.neighbour_thickness)
            over_pos = self._u(rng, c.neighbour_overhang)  # towards side k+1
            over_neg = self._u(rng, c.neighbour_overhang)  # towards side k-1
            shift = float(rng.uniform(-0.004, 0.004))
            if k == pushable:
                shift = 0.0
                if (k + 1) % 4 in gaps:
                    over_pos = min(over_pos, gaps[(k + 1) % 4] - 0.003)
                if (k - 1) % 4 in gaps:
                    over_neg = min(over_neg, gaps[(k - 1) % 4] - 0.003)
            length = s + over_pos + over_neg
            shift += (over_pos - over_neg) / 2
            ang = tyaw + k * math.pi / 2
            d = s / 2 + gap + thick / 2
            cx = tx + d * math.cos(ang) - shift * math.sin(ang)
            cy = ty + d * math.sin(ang) + shift * math.cos(ang)
            blocks.append(Block((thick, length, h + self._u(rng, c.neighbour_extra_height)), (cx, cy), wrap_angle(ang),
                                False, PALETTE[(len(blocks) - 1) % len(PALETTE)], 0.1, f"block{len(blocks)}"))

    @staticmethod
    def _escape_lane(target: Block, pushable: int | None):
        """The target's escape lane (away from the pushable neighbour), kept free of distractors."""
        if pushable is None:
            return None
        s, (tx, ty) = target.size[0], target.position
        ang = target.yaw + (pushable + 2) * math.pi / 2
        return rect_corners(tx + (s / 2 + 0.09) * math.cos(ang), ty + (s / 2 + 0.09) * math.sin(ang), 0.09, s / 2 + 0.03, ang)

    def _add_distractors(self, rng: np.random.Generator, blocks: list[Block], lane) -> None:
        """Loose blocks elsewhere; they must not change the level (clear of every finger corridor)."""
        c, target = self.cfg, blocks[0]
        n_extra = int(rng.integers(c.distractors[0], c.distractors[1] + 1))
        for _ in range(min(n_extra, MAX_BLOCKS - len(blocks))):
            for _attempt in range(30):
                size = (self._u(rng, (0.03, 0.06)), self._u(rng, (0.03, 0.08)), self._u(rng, c.block_height))
                pos = (self._u(rng, (WORKSPACE_X[0] + 0.02, WORKSPACE_X[1] - 0.02)),
                       self._u(rng, (WORKSPACE_Y[0] + 0.02, WORKSPACE_Y[1] - 0.02)))
                cand = Block(size, pos, float(rng.uniform(-math.pi, math.pi)), False,
                             PALETTE[(len(blocks) - 1) % len(PALETTE)], 0.1, f"block{len(blocks)}")
                if any(rects_overlap(cand.corners(0.01), b.corners()) for b in blocks):
                    continue
                if lane is not None and rects_overlap(cand.corners(), lane):
                    continue
                if any(blocked_sides(target, [cand], self._loose())):
                    continue
                blocks.append(cand)
                break

    def _loose(self) -> OcclusionConfig:
        """A wider corridor for distractors, so they sit clearly outside the blocking distance."""
        return OcclusionConfig(self.occ.jaw_open_gap + 0.04, self.occ.finger_thickness)
