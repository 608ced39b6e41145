"""Gymnasium/SB3 API conformance, determinism, bad input and bookkeeping of PushGrasp-v0."""

import os

import gymnasium as gym
import numpy as np
import pybullet as p
import pytest
from gymnasium.utils.env_checker import check_env, env_render_passive_checker
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import prompted_explore  # noqa: F401  (registers PushGrasp-v0)
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.observation import OBS_DIM, decode_observation
from prompted_explore.envs.primitive_schema import Primitive, primitive_to_action
from prompted_explore.envs.rendering import record_episode, write_video
from prompted_explore.envs.scene import Block, Scene


def test_gymnasium_check_env():
    env = gym.make("PushGrasp-v0")
    # the 'human' mode needs a display; it is exercised only where one exists
    check_env(env.unwrapped, skip_render_check=not os.environ.get("DISPLAY"))
    env.close()


def test_sb3_check_env():
    env = PushGraspEnv()
    sb3_check_env(env, warn=True)
    env.close()


def test_rgb_array_render():
    env = gym.make("PushGrasp-v0", render_mode="rgb_array")
    env.reset(seed=0)
    env_render_passive_checker(env.unwrapped)
    frame = env.render()
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # an actual picture, not a blank buffer
    env.close()


def test_human_mode_without_display_is_a_clear_error(monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    with pytest.raises(RuntimeError, match="needs a display"):
        PushGraspEnv(render_mode="human")


def _rollout(env, seed, actions):
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for a in actions:
        obs, *_ = env.step(a)
        out.append(obs)
    return np.stack(out)


def test_same_seed_and_actions_give_identical_observations():
    rng = np.random.default_rng(11)
    actions = rng.uniform(-1, 1, (6, 9))
    e1, e2 = PushGraspEnv(), PushGraspEnv()
    a = _rollout(e1, 5, actions)
    _rollout(e1, 99, rng.uniform(-1, 1, (4, 9)))  # unrelated history in between
    b = _rollout(e1, 5, actions)
    c = _rollout(e2, 5, actions)
    assert np.array_equal(a, b)
    assert np.array_equal(a, c)
    d = _rollout(e2, 6, actions)
    assert not np.array_equal(a[0], d[0])  # a different seed gives a different scene
    e1.close()
    e2.close()


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_non_finite_action_raises(env, bad):
    env.reset(seed=0)
    a = np.zeros(9, dtype=np.float32)
    a[2] = bad
    with pytest.raises(ValueError, match="NaN or inf"):
        env.step(a)


def test_out_of_range_action_is_clipped():
    a = np.array([3.0, 0.2, -7.0, 0.0, 0.5, 0, 0, 0, 0])
    e1, e2 = PushGraspEnv(), PushGraspEnv()
    e1.reset(seed=1)
    e2.reset(seed=1)
    o1, r1, *_ = e1.step(a)
    o2, r2, *_ = e2.step(np.clip(a, -1, 1))
    assert np.array_equal(o1, o2) and r1 == r2
    e1.close()
    e2.close()


def test_observation_decodes_to_the_scene(env):
    obs, info = env.reset(seed=4, options={"occlusion": "high"})
    assert obs.shape == (OBS_DIM,)
    dec = decode_observation(obs)
    assert len(dec["blocks"]) == len(env.scene.blocks)
    tgt = [b for b in dec["blocks"] if b["target"]]
    assert len(tgt) == 1 and tgt[0]["slot"] == 0
    assert tgt[0]["position"][:2] == pytest.approx(info["abstraction"]["target"]["position"], abs=2e-3)
    assert tgt[0]["size"] == pytest.approx(env.scene.target.size, abs=1e-6)
    assert dec["robot"]["opening"] > 0.05  # the jaw is open at home
    prim = Primitive("push", {"x": 0.7, "y": 0.1, "direction": 1.0, "length": 0.05})
    obs, *_ = env.step(primitive_to_action(prim))
    hist = decode_observation(obs)["history"]
    assert hist[0]["primitive"] == "push"
    for k, v in prim.params.items():
        assert hist[0]["params"][k] == pytest.approx(v, abs=1e-4)
    assert decode_observation(obs)["progress"] == pytest.approx(0.1)


def test_info_and_abstraction_contents(env):
    _, info = env.reset(seed=2)
    ab = info["abstraction"]
    assert {"target", "blocks", "gripper", "last_actions", "occlusion", "step"} <= set(ab)
    assert len(ab["target"]["sides"]) == 4 and all("gap" in s for s in ab["target"]["sides"])
    a = primitive_to_action(Primitive("grasp", {"x": 0.6, "y": 0.15, "z": 0.03, "yaw": 0.0}))
    _, _, _, _, info = env.step(a)
    assert info["primitive"] == "grasp"
    assert info["outcome"]["grasp_attempted"] is True
    assert info["counters"]["grasps"] == 1 and info["counters"]["primitives"] == 1
    assert info["counters"]["episode_sim_steps"] > 0
    assert info["abstraction"]["last_actions"][0]["primitive"] == "grasp"


def test_truncates_after_max_primitives():
    env = PushGraspEnv(max_primitives=3)
    env.reset(seed=0)
    push_in_air = primitive_to_action(Primitive("push", {"x": 0.55, "y": -0.2, "direction": 3.0, "length": 0.02}))
    flags = [tuple(env.step(push_in_air)[2:4]) for _ in range(3)]
    assert flags[-1] == (False, True)
    assert all(f == (False, False) for f in flags[:-1])
    env.close()


def test_block_knocked_off_the_table_is_handled(env):
    env.reset(seed=3)
    body = env._bodies[1]
    p.resetBasePositionAndOrientation(body, [1.2, 0.0, 0.3], [0, 0, 0, 1], physicsClientId=env.sim.client)
    push_in_air = primitive_to_action(Primitive("push", {"x": 0.55, "y": -0.2, "direction": 3.0, "length": 0.02}))
    obs, reward, terminated, truncated, info = env.step(push_in_air)
    assert np.all(np.isfinite(obs))
    assert info["left_workspace"] == [1]
    assert reward == pytest.approx(-env.cfg.task.workspace_penalty)
    assert not terminated
    assert decode_observation(obs)["blocks"][1]["slot"] != 1  # slot 1 is now an absent row
    obs, reward, *_ = env.step(push_in_air)
    assert reward == 0.0  # the penalty is charged once per block


def test_target_leaving_the_workspace_terminates(env):
    env.reset(seed=3)
    p.resetBasePositionAndOrientation(env._bodies[0], [0.9, 0.35, 0.03], [0, 0, 0, 1], physicsClientId=env.sim.client)
    push_in_air = primitive_to_action(Primitive("push", {"x": 0.55, "y": -0.2, "direction": 3.0, "length": 0.02}))
    _, reward, terminated, truncated, info = env.step(push_in_air)
    assert terminated and not truncated and not info["success"]
    assert reward < 0


def test_scene_option_and_scene_files(tmp_path):
    from prompted_explore.envs.scene import save_scene

    scene = Scene((Block((0.05, 0.05, 0.05), (0.66, 0.02), 0.3, True),), name="solo")
    path = tmp_path / "solo.yaml"
    save_scene(scene, path)
    env = PushGraspEnv(scene_files=[str(tmp_path)])
    _, info = env.reset(seed=0)
    assert info["scene"] == "solo" and info["initial_occlusion"] == "low"
    assert len(env._bodies) == 1
    env.close()


def test_unknown_option_is_rejected():
    with pytest.raises(ValueError, match="unknown"):
        PushGraspEnv(task={"max_primitive": 3})


def test_episode_video(tmp_path):
    env = PushGraspEnv(render_mode="rgb_array", max_primitives=2)
    push = primitive_to_action(Primitive("push", {"x": 0.7, "y": 0.1, "direction": 1.0, "length": 0.05}))
    res = record_episode(env, lambda o, i: push, tmp_path / "ep.gif", seed=0)
    assert res["steps"] == 2
    assert (tmp_path / "ep.gif").stat().st_size > 1000
    mp4 = write_video([env.render()] * 3, tmp_path / "ep.mp4")
    assert mp4.stat().st_size > 100
    with pytest.raises(ValueError, match="unsupported"):
        write_video([env.render()], tmp_path / "ep.avi")
    env.close()


def test_shipped_env_config_is_accepted():
    from pathlib import Path

    import yaml

    cfg = yaml.safe_load((Path(__file__).resolve().parents[1] / "conf" / "env" / "push_grasp.yaml").read_text())
    env = PushGraspEnv(config=cfg)
    assert env.cfg.task.max_primitives == cfg["task"]["max_primitives"]
    assert env.cfg.sim.time_step == pytest.approx(1 / 240)
    env.close()


def test_robot_jaw_matches_the_occlusion_definition(env):
    # "blocked" is defined from the jaw's open gap: keep the robot and the definition in step
    assert env.robot.open_gap == pytest.approx(env.cfg.occlusion.jaw_open_gap, abs=0.005)


def test_demo_main_job(tmp_path):
    from prompted_explore.demo import main

    res = main(["--out", str(tmp_path / "d.gif"), "--occlusion", "low", "--seed", "1"])
    assert res["success"] and (tmp_path / "d.gif").exists()


def test_the_abstraction_is_plain_json_after_every_kind_of_outcome():
    """Prompts write xi(s) as JSON (prompt.render_full, the GPT-4o mini prompt): every value must be a plain
    Python one. A grasp whose descent stops on a block made a numpy bool and crashed the full prompt."""
    import json

    from prompted_explore.envs.primitives import PrimitiveOutcome
    from prompted_explore.guidance.prompt import render_full

    out = PrimitiveOutcome("grasp", descent_blocked=np.bool_(True), held=np.bool_(False), held_other=np.int64(2),
                           target_lift=np.float64(0.01), blocks_moved=[np.int64(1)], sim_steps=np.int64(5))
    d = out.as_dict()
    assert json.loads(json.dumps(d)) == d and type(d["descent_blocked"]) is bool and type(d["held_other"]) is int
    env = PushGraspEnv()
    _, info = env.reset(seed=3, options={"occlusion": "high"})
    rng = np.random.default_rng(0)
    outcomes = set()
    for _ in range(8):  # random primitives in clutter: grasps onto neighbours, pushes, misses
        _, _, term, trunc, info = env.step(rng.uniform(-1, 1, env.action_space.shape).astype(np.float32))
        render_full(info["abstraction"])  # raises on a non-JSON value
        outcomes |= {k for a in info["abstraction"]["last_actions"] for k, v in a["outcome"].items() if v}
        if term or trunc:
            _, info = env.reset(seed=4, options={"occlusion": "high"})
    env.close()
    assert outcomes  # the loop did produce outcomes to write
