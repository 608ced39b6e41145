"""Seeded physical behaviour of the primitives (counts, never wall-clock)."""

import math

import numpy as np
import pytest

from prompted_explore.envs.primitive_schema import WORKSPACE_X, WORKSPACE_Y, Primitive, primitive_to_action
from prompted_explore.envs.scene import Block, Scene
from prompted_explore.guidance.heuristic import heuristic_primitive

N = 20


def _grasp(x, y, yaw, z=0.025):
    return primitive_to_action(Primitive("grasp", {"x": x, "y": y, "z": z, "yaw": yaw}))


def test_isolated_target_well_aimed_grasp_is_held_and_lifted(env):
    rng = np.random.default_rng(2026)
    ok = 0
    for i in range(N):
        s = float(rng.uniform(0.045, 0.055))
        x = float(rng.uniform(WORKSPACE_X[0] + 0.03, WORKSPACE_X[1] - 0.03))
        y = float(rng.uniform(WORKSPACE_Y[0] + 0.03, WORKSPACE_Y[1] - 0.03))
        yaw = float(rng.uniform(-math.pi / 4, math.pi / 4))
        scene = Scene((Block((s, s, s), (x, y), yaw, True),), name=f"iso{i}")
        env.reset(seed=i, options={"scene": scene})
        _, reward, terminated, _, info = env.step(_grasp(x, y, yaw, z=min(0.025, s / 2)))
        ok += info["success"] and info["outcome"]["held"] and terminated and reward > 0
    assert ok / N >= 0.95


def test_high_occlusion_direct_grasp_fails(env):
    fails = 0
    for i in range(N):
        _, info = env.reset(seed=1000 + i, options={"occlusion": "high"})
        t = info["abstraction"]["target"]
        # aim well: at the target, along its own axis (the best a grasp can do without a push)
        _, _, _, _, info = env.step(_grasp(*t["position"], t["yaw"]))
        fails += not info["success"]
    assert fails / N >= 0.90


def test_clearing_push_then_grasp_beats_direct_grasp(env):
    direct = pushed = 0
    for i in range(N):
        _, info = env.reset(seed=2000 + i, options={"occlusion": "high"})
        t = info["abstraction"]["target"]
        direct += env.step(_grasp(*t["position"], t["yaw"]))[4]["success"]
        _, info = env.reset(seed=2000 + i, options={"occlusion": "high"})
        push = heuristic_primitive(info["abstraction"])
        assert push.name == "push"
        _, _, _, _, info = env.step(primitive_to_action(push))
        grasp = heuristic_primitive(info["abstraction"])
        pushed += env.step(primitive_to_action(grasp))[4]["success"]
    assert pushed / N >= 0.6
    assert pushed / N >= direct / N + 0.5


def test_push_moves_the_contacted_block_along_the_push_direction(env):
    rng = np.random.default_rng(5)
    for i in range(10):
        direction = float(rng.uniform(-math.pi, math.pi))
        x, y = 0.65 + 0.02 * math.cos(direction + 1), 0.02 * math.sin(direction + 1)
        scene = Scene((Block((0.05, 0.05, 0.05), (x, y), float(rng.uniform(-0.5, 0.5)), True),), name="push")
        env.reset(seed=i, options={"scene": scene})
        # leading face 1.5 cm behind the block's back face, pushing through its centre
        back = 0.025 / max(abs(math.cos(direction - scene.target.yaw)), abs(math.sin(direction - scene.target.yaw)))
        sx, sy = x - (back + 0.015) * math.cos(direction), y - (back + 0.015) * math.sin(direction)
        before = np.array(info_pos(env))
        _, _, _, _, info = env.step(primitive_to_action(Primitive("push", {"x": sx, "y": sy, "direction": direction, "length": 0.07})))
        moved = np.array(info_pos(env)) - before
        assert info["outcome"]["blocks_moved"] == [0]
        along = moved @ np.array([math.cos(direction), math.sin(direction)])
        assert along > 0.03, (i, moved)
        assert abs(moved @ np.array([-math.sin(direction), math.cos(direction)])) < 0.5 * along


def info_pos(env):
    return env.scene_abstraction()["target"]["position"]


@pytest.mark.parametrize("level", ["low", "medium", "high"])
def test_physics_stays_finite_under_random_actions(env, level):
    rng = np.random.default_rng(9)
    obs, _ = env.reset(seed=9, options={"occlusion": level})
    for _ in range(15):
        obs, r, term, trunc, _ = env.step(rng.uniform(-1, 1, 9))
        assert np.all(np.isfinite(obs)) and np.isfinite(r)
        if term or trunc:
            obs, _ = env.reset(seed=int(rng.integers(1000)), options={"occlusion": level})
