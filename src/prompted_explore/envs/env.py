"""``PushGrasp-v0``: a KUKA iiwa must push clutter away from a target block, then grasp and lift it.

One step is one primitive (see :mod:`primitive_schema` for the action, :mod:`observation` for the
observation layout, :mod:`task` for reward and termination, :mod:`scene` for occlusion levels and
scene files). Everything random flows from ``reset(seed=...)`` through ``self.np_random``.
"""

from __future__ import annotations

import math
from collections import deque
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
import pybullet as p

from prompted_explore.envs.abstraction import scene_abstraction
from prompted_explore.envs.action_frame import ActionFrame, TargetPose
from prompted_explore.envs.observation import (
    HISTORY,
    MAX_BLOCKS,
    OBS_HIGH,
    OBS_LOW,
    ActionRecord,
    encode_observation,
    encode_sides,
    observation_dim,
    scale_observation,
)
from prompted_explore.envs.primitive_schema import ACTION_DIM, Primitive
from prompted_explore.envs.primitives import PrimitiveExecutor
from prompted_explore.envs.robot import KukaWsg50
from prompted_explore.envs.scene import (
    Block,
    Scene,
    SceneSampler,
    blocked_sides,
    load_scene,
    load_scene_dir,
    scene_occlusion,
    side_gaps,
)
from prompted_explore.envs.settings import EnvConfig, ObservationConfig, build_env_config
from prompted_explore.envs.sim import Simulator
from prompted_explore.envs.task import PushGraspTask

__all__ = ["EnvConfig", "ObservationConfig", "PushGraspEnv"]

HOME = np.array([0.65, 0.0, 0.25])
PARKING_Z = -1.0


class PushGraspEnv(gym.Env):
    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 4}

    def __init__(self, render_mode: str | None = None, config: EnvConfig | dict | None = None, **overrides: Any) -> None:
        super().__init__()
        if render_mode not in (None, "rgb_array", "human"):
            raise ValueError(f"render_mode must be None, 'rgb_array' or 'human', got {render_mode!r}")
        self.render_mode = render_mode
        self.cfg = build_env_config(config, overrides)  # conf/env/push_grasp.yaml under the caller's settings
        if render_mode == "human":
            from dataclasses import replace

            self.cfg.sim = replace(self.cfg.sim, gui=True)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (ACTION_DIM,), dtype=np.float32)
        obs_dim = observation_dim(self.cfg.observation.sides)
        self.observation_space = gym.spaces.Box(OBS_LOW, OBS_HIGH, (obs_dim,), dtype=np.float32)
        self.sim = Simulator(self.cfg.sim)
        self.robot = KukaWsg50(self.sim, self.cfg.robot)
        self.robot.home(HOME)
        self.executor = PrimitiveExecutor(self.robot, self.cfg.motion)
        self.frame = ActionFrame(self.cfg.action)
        self.task = PushGraspTask(self.cfg.task)
        self.sampler = SceneSampler(self.cfg.sampler, self.cfg.occlusion)
        self.scenes = self._load_scenes(self.cfg.scene_files)
        self._base_state = self.sim.save_state()
        self._bodies: list[int] = []
        self._specs: list[Block] = []
        self._removed: set[int] = set()
        self._out: set[int] = set()
        self._history: deque[ActionRecord] = deque(maxlen=HISTORY)
        self._history_dicts: deque[dict] = deque(maxlen=HISTORY)
        self.scene: Scene | None = None
        self.target_index = 0
        self._counts = {"primitives": 0, "pushes": 0, "grasps": 0}
        self._episode_start_steps = 0

    @staticmethod
    def _load_scenes(paths) -> list[Scene]:
        scenes: list[Scene] = []
        for path in paths:
            path = Path(path)
            scenes.extend(load_scene_dir(path) if path.is_dir() else [load_scene(path)])
        return scenes

    # -- world -----------------------------------------------------------------------------------
    def _clear_blocks(self) -> None:
        for body in reversed(self._bodies):  # reverse order keeps Bullet's object arrays unshuffled
            self.sim.remove_body(body)
        self._bodies, self._specs = [], []

    def _spawn(self, scene: Scene) -> None:
        cid = self.sim.client
        # Row 0 of the observation is the target: order the bodies target first, then scene order.
        order = [scene.target_index] + [i for i in range(len(scene.blocks)) if i != scene.target_index]
        for i in order:
            b = scene.blocks[i]
            half = [s / 2 for s in b.size]
            col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=cid)
            vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=list(b.color), physicsClientId=cid)
            body = p.createMultiBody(
                b.mass, col, vis, [b.position[0], b.position[1], half[2] + 1e-4],
                p.getQuaternionFromEuler([0, 0, b.yaw]), physicsClientId=cid,
            )
            p.changeDynamics(body, -1, lateralFriction=0.8, spinningFriction=0.001, rollingFriction=0.0, physicsClientId=cid)
            self._bodies.append(body)
            self._specs.append(b)
        self.target_index = 0

    def _live_blocks(self) -> list[Block | None]:
        cid = self.sim.client
        out: list[Block | None] = []
        for i, (body, spec) in enumerate(zip(self._bodies, self._specs)):
            if i in self._removed:
                out.append(None)
                continue
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            yaw = p.getEulerFromQuaternion(orn)[2]
            out.append(Block(spec.size, (pos[0], pos[1]), yaw, i == self.target_index, spec.color, spec.mass, spec.name))
        return out

    def _remove_fallen(self) -> list[int]:
        """Park blocks that fell off the table or went non-finite, so physics stays bounded."""
        cid = self.sim.client
        tx, ty = self.cfg.sim.table_x, self.cfg.sim.table_y
        parked = []
        for i, body in enumerate(self._bodies):
            if i in self._removed:
                continue
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            finite = all(math.isfinite(v) for v in (*pos, *orn))
            on_table = finite and tx[0] <= pos[0] <= tx[1] and ty[0] <= pos[1] <= ty[1] and pos[2] > -0.02
            if not on_table:
                p.resetBasePositionAndOrientation(body, [0.0, -2.0 - 0.3 * i, PARKING_Z], [0, 0, 0, 1], physicsClientId=cid)
                p.changeDynamics(body, -1, mass=0.0, physicsClientId=cid)  # static: no more simulation cost
                self._removed.add(i)
                parked.append(i)
        return parked

    # -- gym API ---------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        options = options or {}
        self._clear_blocks()
        self.sim.restore_state(self._base_state)
        self.robot.home(HOME)
        scene = options.get("scene")
        if isinstance(scene, (str, Path)):
            scene = load_scene(scene)
        if scene is None and self.scenes:
            scene = self.scenes[int(self.np_random.integers(len(self.scenes)))]
        if scene is None:
            scene = self.sampler.sample(self.np_random, options.get("occlusion"))
        self.scene = scene
        self._spawn(scene)
        self._removed, self._out = set(), set()
        self._history.clear()
        self._history_dicts.clear()
        self._counts = {"primitives": 0, "pushes": 0, "grasps": 0}
        self.executor.settle(self._bodies)
        self._episode_start_steps = self.sim.steps
        self._initial_occlusion = scene_occlusion(scene, self.cfg.occlusion)
        return self._observation(), self._info(extra={"success": False})

    def step(self, action):
        if self.scene is None:
            raise RuntimeError("call reset() before step()")
        prim = self.frame.to_primitive(action, self.target_pose())  # ValueError on NaN/inf; clips the rest
        outcome = self.executor.execute(prim, self._bodies, [s.size for s in self._specs], self.target_index)
        self._counts["primitives"] += 1
        self._counts["grasps" if prim.name == "grasp" else "pushes"] += 1
        held = outcome.held
        if prim.name == "grasp" and not (held and outcome.target_lift >= self.cfg.task.success_height):
            self.executor.release(self._bodies)
        self._remove_fallen()
        positions = []
        cid = self.sim.client
        for i, body in enumerate(self._bodies):
            if i in self._removed:
                positions.append((0.0, 0.0, PARKING_Z))
            else:
                positions.append(tuple(p.getBasePositionAndOrientation(body, physicsClientId=cid)[0]))
        res = self.task.evaluate(held, outcome.target_lift, positions, self._out, self.target_index, self._counts["primitives"])
        self._out.update(res.left_workspace)
        ok = held if prim.name == "grasp" else bool(outcome.blocks_moved)
        self._history.appendleft(ActionRecord(prim, ok))
        self._history_dicts.appendleft(
            {"primitive": prim.name, "params": {k: round(v, 3) for k, v in prim.params.items()}, "outcome": outcome.as_dict()}
        )
        info = self._info(
            extra={
                "success": res.success,
                "primitive": prim.name,
                "params": dict(prim.params),
                "outcome": outcome.as_dict(),
                "left_workspace": res.left_workspace,
            }
        )
        if self.render_mode == "human":
            self.render()
        return self._observation(), float(res.reward), res.terminated, res.truncated, info

    # -- action frame ----------------------------------------------------------------------------
    def target_pose(self) -> TargetPose | None:
        """The target's pose now: the origin of a ``target`` action frame (None once it is off the table)."""
        if not self._bodies or self.target_index in self._removed:
            return None
        pos, orn = p.getBasePositionAndOrientation(self._bodies[self.target_index], physicsClientId=self.sim.client)
        return TargetPose(pos[0], pos[1], p.getEulerFromQuaternion(orn)[2])

    def encode_primitive(self, prim: Primitive, other_head: np.ndarray | None = None) -> np.ndarray:
        """The action that executes the world primitive ``prim`` now, in this env's action frame
        (how proposals and the heuristic enter the policy's action space)."""
        return self.frame.to_action(prim, self.target_pose(), other_head)

    # -- observation / info ----------------------------------------------------------------------
    def _observation(self) -> np.ndarray:
        cid = self.sim.client
        rows: list[dict | None] = []
        for i, (body, spec) in enumerate(zip(self._bodies, self._specs)):
            if i in self._removed:
                rows.append(None)
                continue
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=cid)
            rows.append({"position": pos, "orientation": orn, "size": spec.size, "target": i == self.target_index})
        rows += [None] * (MAX_BLOCKS - len(rows))
        tool, yaw = self.robot.tool_pose()
        progress = self._counts["primitives"] / self.cfg.task.max_primitives
        obs = encode_observation(tool, yaw, self.robot.gripper_opening(), rows, list(self._history), progress)
        obs = scale_observation(obs, self.cfg.observation.scaling)
        if not self.cfg.observation.sides:
            return obs
        return np.concatenate([obs, self._side_rows()]).astype(np.float32)

    def _side_rows(self) -> np.ndarray:
        """The target's side gaps and blocked flags, as the scene abstraction computes them."""
        live = self._live_blocks()
        target = live[self.target_index] if self.target_index < len(live) else None
        if target is None:
            return encode_sides(None, None)
        others = [b for i, b in enumerate(live) if b is not None and i != self.target_index]
        return encode_sides(side_gaps(target, others), blocked_sides(target, others, self.cfg.occlusion), target.yaw)

    def scene_abstraction(self) -> dict:
        """xi(s): the structured scene description the LLM prompt is built from."""
        if self.scene is None:
            raise RuntimeError("call reset() before asking for the scene abstraction")
        tool, yaw = self.robot.tool_pose()
        return scene_abstraction(
            self._live_blocks(), self.target_index, tool, yaw, self.robot.gripper_opening(),
            list(self._history_dicts), self._counts["primitives"], self.cfg.task.max_primitives, self.cfg.occlusion,
        )

    def _info(self, extra: dict) -> dict:
        abstraction = self.scene_abstraction()
        return {
            **extra,
            "scene": self.scene.name if self.scene else "",
            "initial_occlusion": self._initial_occlusion,
            "occlusion": abstraction["occlusion"],
            "counters": {
                **self._counts,
                "blocks_out_of_workspace": len(self._out),
                "episode_sim_steps": self.sim.steps - self._episode_start_steps,
            },
            "abstraction": abstraction,
        }

    # -- rendering -------------------------------------------------------------------------------
    def render(self):
        if self.render_mode == "rgb_array":
            from prompted_explore.envs.rendering import render_rgb

            return render_rgb(self.sim.client, self.cfg.render_width, self.cfg.render_height)
        return None

    def close(self) -> None:
        self.sim.close()
