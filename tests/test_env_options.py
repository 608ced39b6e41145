"""The calibrated env options (target-relative action frame; observation scaling, calibrated to none): the mapping,
and the physical checks of tests/test_physics.py repeated in the new frame (seeded counts)."""

import math
from pathlib import Path

import numpy as np
import pytest

from first_setting import FIRST_SETTING, action_config, first_setting
from prompted_explore.envs.action_frame import ActionFrame, TargetPose
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.observation import (
    OBS_DIM,
    SIDES_DIM,
    decode_observation,
    scale_observation,
    unscale_observation,
)
from prompted_explore.envs.primitive_schema import GRASP, Primitive
from prompted_explore.evaluation.policies import heuristic_policy
from prompted_explore.guidance.heuristic import heuristic_primitive

N = 20
# the first calibrated change: the first setting (tests/first_setting.py) with target-frame actions
CALIBRATED = first_setting(action={"frame": "target"}, observation={"scaling": "none"})


@pytest.fixture(scope="module")
def tenv():
    e = PushGraspEnv(config=CALIBRATED)
    yield e
    e.close()


def _centred_grasp(z: float = 0.025) -> np.ndarray:
    """A grasp at offset 0 from the target, along the target's own axis (head value 0 = 'at the target')."""
    a = np.zeros(9, dtype=np.float32)
    a[0], a[3] = 1.0, GRASP.spec("z").to_normalized(z)
    return a


@pytest.mark.parametrize("push_direction", ["world", "bearing"])
def test_target_frame_round_trip_and_origin(push_direction):
    frame = ActionFrame(action_config(frame="target", push_direction=push_direction))
    pose = TargetPose(0.66, -0.05, 0.3)
    rng = np.random.default_rng(0)
    for _ in range(200):
        a = rng.uniform(-0.99, 0.99, 9).astype(np.float32)
        prim = frame.to_primitive(a, pose)
        back = frame.to_action(prim, pose, other_head=a[5:9] if prim.name == "grasp" else a[1:5])
        assert np.allclose(back, np.where(np.arange(9) == 0, back, a), atol=1e-5), (a, back)
    g = frame.to_primitive(_centred_grasp(), pose)
    assert g.name == "grasp" and (g.params["x"], g.params["y"]) == pytest.approx((0.66, -0.05))
    assert g.params["yaw"] == pytest.approx(0.3)
    push = Primitive("push", {"x": 0.66 + 0.06, "y": -0.05, "direction": math.pi, "length": 0.05})
    assert frame.to_action(push, pose)[5] == pytest.approx(0.5)  # 6 cm of a 12 cm reach
    if push_direction == "bearing":  # aimed at the target's centre: direction head 0
        assert frame.to_action(push, pose)[7] == pytest.approx(0.0, abs=1e-6)
        aimed = frame.to_primitive(np.array([-1, 0, 0, 0, 0, -0.5, 0.5, 0, 0], dtype=np.float32), pose)
        assert aimed.params["direction"] == pytest.approx(math.atan2(-0.06, 0.06))
    with pytest.raises(ValueError, match="NaN or inf"):
        frame.to_primitive(np.full(9, np.nan), pose)
    with pytest.raises(ValueError, match="action.frame"):
        action_config(frame="camera")


@pytest.mark.parametrize("scaling", ["affine", "affine_target"])
def test_scaling_is_inverted_and_keeps_absent_rows_zero(scaling):
    env, world = PushGraspEnv(config=first_setting(observation={"scaling": scaling})), PushGraspEnv(config=FIRST_SETTING)
    obs, _ = env.reset(seed=3, options={"occlusion": "high"})
    metres, _ = world.reset(seed=3, options={"occlusion": "high"})
    assert np.allclose(unscale_observation(obs, scaling), metres, atol=1e-5)
    assert np.allclose(scale_observation(metres, scaling), obs, atol=1e-5)
    assert np.abs(obs[:3]).max() < 3 and np.abs(obs).max() <= 5
    assert obs.shape == (OBS_DIM,) and env.observation_space.contains(obs)
    dec, ref = decode_observation(obs, scaling=scaling), decode_observation(metres)
    assert [b["position"] for b in dec["blocks"]] == [pytest.approx(b["position"], abs=1e-5) for b in ref["blocks"]]
    present = int(sum(metres[6 + 12 * i] > 0.5 for i in range(8)))
    assert present < 8 and not obs[6 + 12 * present: 6 + 12 * (present + 1)].any()  # an absent row stays zeros
    if scaling == "affine_target":  # a neighbour's row holds its offset from the target in 10 cm
        assert obs[6 + 12 + 2] == pytest.approx((metres[6 + 12 + 2] - metres[6 + 2]) / 0.1, abs=1e-4)
    env.close()
    world.close()
    with pytest.raises(ValueError, match="observation.scaling"):
        PushGraspEnv(config=first_setting(observation={"scaling": "zscore"}))


def test_offset_zero_grasp_in_low_scenes_holds(tenv):
    ok = 0
    for i in range(N):
        tenv.reset(seed=3000 + i, options={"occlusion": "low"})
        ok += tenv.step(_centred_grasp())[4]["success"]
    assert ok / N >= 0.9


def test_direct_grasp_in_a_high_pocket_fails_in_the_target_frame(tenv):
    fails = 0
    for i in range(N):
        tenv.reset(seed=1000 + i, options={"occlusion": "high"})
        fails += not tenv.step(_centred_grasp())[4]["success"]
    assert fails / N >= 0.9


def test_heuristic_through_the_target_frame_matches_the_world_frame(tenv):
    """encode_primitive writes a world primitive in the env's frame: the heuristic's push-then-grasp
    succeeds as often as in the world frame, episode for episode."""
    world = PushGraspEnv(config=FIRST_SETTING)
    policies = {"target": heuristic_policy(tenv.encode_primitive), "world": heuristic_policy()}
    wins = {"target": 0, "world": 0}
    for i in range(10):
        for name, env in (("target", tenv), ("world", world)):
            _, info = env.reset(seed=2000 + i, options={"occlusion": "high"})
            for _ in range(3):
                obs, _, term, trunc, info = env.step(policies[name](None, info))
                if term or trunc:
                    break
            wins[name] += info["success"]
    world.close()
    assert wins["target"] >= 6 and abs(wins["target"] - wins["world"]) <= 1
    _, info = tenv.reset(seed=7, options={"occlusion": "low"})
    prim = heuristic_primitive(info["abstraction"])
    executed = tenv.frame.to_primitive(tenv.encode_primitive(prim), tenv.target_pose())
    for k, v in prim.params.items():
        assert executed.params[k] == pytest.approx(v, abs=1e-4)


def test_calibrated_env_is_deterministic():
    rng = np.random.default_rng(5)
    actions = rng.uniform(-1, 1, (5, 9))
    runs = []
    for _ in range(2):
        env = PushGraspEnv(config=CALIBRATED)
        obs, _ = env.reset(seed=11)
        seq = [obs]
        for a in actions:
            obs, *_ = env.step(a)
            seq.append(obs)
        runs.append(np.stack(seq))
        env.close()
    assert np.array_equal(runs[0], runs[1])


def test_scene_cli_evaluates_in_the_given_env(tmp_path, capsys):
    """A policy is evaluated in the env it acts in: the heuristic through the target frame (run config
    or env file) succeeds on the shipped low scenes as in the world frame; a file that is no env
    config is a clear error."""
    import json

    import yaml

    from prompted_explore.evaluation.scenes import main

    scenes = str(Path(__file__).resolve().parents[1] / "experiments" / "scenes" / "low")
    run_cfg = tmp_path / "config.yaml"
    run_cfg.write_text(yaml.safe_dump({"env": CALIBRATED, "seed": 0}))
    world_cfg = tmp_path / "world_env.yaml"
    world_cfg.write_text(yaml.safe_dump(FIRST_SETTING))
    results = {}
    for name, extra in (("target", ["--env-config", str(run_cfg)]), ("world", ["--env-config", str(world_cfg)])):
        assert main(["--scenes", scenes, "--policy", "heuristic", "--json", *extra]) == 0
        results[name] = json.loads(capsys.readouterr().out.strip().splitlines()[-1])["all"]["success_rate"]
    assert results["target"] >= 0.9 and results["target"] == results["world"]
    broken = tmp_path / "world.yaml"
    broken.write_text("defaults: [push_grasp]\naction: {frame: world}\n")
    with pytest.raises(ValueError, match="not an env config"):
        main(["--scenes", scenes, "--policy", "heuristic", "--env-config", str(broken)])


SIDES = first_setting(action={"frame": "target"}, observation={"scaling": "none", "sides": True}, motion={"blocked_grasp": "abort"})


@pytest.fixture(scope="module")
def senv():
    e = PushGraspEnv(config=SIDES)
    yield e
    e.close()


def test_side_rows_are_the_abstractions_sides_and_follow_a_clearing_push(senv):
    """observation.sides appends what the abstraction tells the LLM: gaps / 0.2 m and blocked flags per
    side, normals in the world. The base layout is unchanged, and after the heuristic's clearing push the
    rows report the side the push freed."""
    base = PushGraspEnv(config=first_setting(action={"frame": "target"}, motion={"blocked_grasp": "abort"}))
    freed = 0
    for i in range(10):
        obs, info = senv.reset(seed=1000 + i, options={"occlusion": "high"})
        ref, _ = base.reset(seed=1000 + i, options={"occlusion": "high"})
        assert obs.shape == (OBS_DIM + SIDES_DIM,) and senv.observation_space.contains(obs)
        assert np.array_equal(obs[:OBS_DIM], ref)
        sides = decode_observation(obs)["sides"]
        for got, want in zip(sides, info["abstraction"]["target"]["sides"]):
            assert got["blocked"] == want["blocked"] and got["gap"] == pytest.approx(want["gap"], abs=1e-3)
            assert math.remainder(got["normal_yaw"] - want["normal_yaw"], 2 * math.pi) == pytest.approx(0, abs=1e-3)
        assert sum(s["blocked"] for s in sides) >= 3  # a high pocket: at most one side free
        obs, _, term, _, info = senv.step(senv.encode_primitive(heuristic_primitive(info["abstraction"])))
        if not term and info["abstraction"]["target"]["free_grasp_yaws"]:
            axes = decode_observation(obs)["sides"]
            freed += any(not axes[a]["blocked"] and not axes[a + 2]["blocked"] for a in (0, 1))
    base.close()
    assert freed >= 5  # the rows track the scene: a freed closing axis shows in them
    obs, _ = senv.reset(seed=3, options={"occlusion": "low"})
    assert not any(s["blocked"] for s in decode_observation(obs)["sides"])


def test_sides_keep_the_physical_checks_and_determinism(senv):
    ok = fails = 0
    for i in range(N):
        senv.reset(seed=3000 + i, options={"occlusion": "low"})
        ok += senv.step(_centred_grasp())[4]["success"]
        senv.reset(seed=1000 + i, options={"occlusion": "high"})
        fails += not senv.step(_centred_grasp())[4]["success"]
    assert ok / N >= 0.9 and fails / N >= 0.9
    actions = np.random.default_rng(5).uniform(-1, 1, (4, 9))
    runs = []
    for _ in range(2):
        env = PushGraspEnv(config=SIDES)
        seq = [env.reset(seed=11)[0]] + [env.step(a)[0] for a in actions]
        runs.append(np.stack(seq))
        env.close()
    assert np.array_equal(runs[0], runs[1])
    with pytest.raises(ValueError, match="shape"):
        decode_observation(np.zeros(OBS_DIM + 3))


def test_polar_push_frame_round_trip_and_conventions():
    """push_start=polar: head 0 starts on the target's own +x side, the distance head spans polar_distance,
    direction head 0 aims at the target's centre; the mapping inverts; contradictory settings are refused."""
    frame = ActionFrame(action_config(frame="target", push_start="polar"))
    pose = TargetPose(0.66, -0.05, 0.3)
    rng = np.random.default_rng(1)
    inverted = 0
    for _ in range(200):
        a = rng.uniform(-0.99, 0.99, 9).astype(np.float32)
        a[0] = -1.0
        prim = frame.to_primitive(a, pose)
        theta, d = 0.3 + a[5] * math.pi, 0.05 + (a[6] + 1) / 2 * 0.10
        if (prim.params["x"], prim.params["y"]) != pytest.approx((0.66 + d * math.cos(theta), -0.05 + d * math.sin(theta))):
            continue  # the start left the workspace and was clipped into it, as in every frame
        inverted += 1
        assert np.allclose(frame.to_action(prim, pose)[5:9], a[5:9], atol=1e-4)
    assert inverted >= 150
    head = np.array([-1, 0, 0, 0, 0, 0.0, 0.0, 0.0, 0.0], dtype=np.float32)  # +x side, 10 cm, aimed, mid length
    push = frame.to_primitive(head, pose)
    assert (push.params["x"], push.params["y"]) == pytest.approx((0.66 + 0.1 * math.cos(0.3), -0.05 + 0.1 * math.sin(0.3)))
    assert math.remainder(push.params["direction"] - (0.3 + math.pi), 2 * math.pi) == pytest.approx(0.0, abs=1e-6)
    head[7] = 1.0  # the edge of the deviation band: 30 degrees off the bearing
    off = frame.to_primitive(head, pose)
    assert math.remainder(off.params["direction"] - (0.3 + math.pi), 2 * math.pi) == pytest.approx(frame.cfg.polar_deviation, abs=1e-6)
    sideways = Primitive("push", {"x": push.params["x"], "y": push.params["y"], "direction": 0.3 + math.pi / 2, "length": 0.05})
    assert frame.to_action(sideways, pose)[7] == pytest.approx(-1.0)  # beyond the band: projected onto its edge
    with pytest.raises(ValueError, match="push_start"):
        action_config(frame="target", push_start="spiral")
    with pytest.raises(ValueError, match="push_direction"):
        action_config(frame="target", push_start="polar", push_direction="bearing")
    with pytest.raises(ValueError, match="polar_distance"):
        action_config(frame="target", push_start="polar", polar_distance=(0.1, 0.05))


def test_polar_frame_keeps_the_physical_checks():
    """In the polar frame: an offset-0 grasp in a low scene holds, a direct grasp in a high pocket fails,
    and the heuristic's push-then-grasp, projected onto the frame, still clears most high pockets."""
    env = PushGraspEnv(config={**CALIBRATED, "action": {"frame": "target", "push_start": "polar"},
                               "motion": {"blocked_grasp": "abort"}})
    ok = fails = wins = 0
    for i in range(N):
        env.reset(seed=3000 + i, options={"occlusion": "low"})
        ok += env.step(_centred_grasp())[4]["success"]
        env.reset(seed=1000 + i, options={"occlusion": "high"})
        fails += not env.step(_centred_grasp())[4]["success"]
    for i in range(10):
        _, info = env.reset(seed=2000 + i, options={"occlusion": "high"})
        for _ in range(3):
            _, _, term, trunc, info = env.step(env.encode_primitive(heuristic_primitive(info["abstraction"])))
            if term or trunc:
                break
        wins += info["success"]
    env.close()
    assert ok / N >= 0.9 and fails / N >= 0.9 and wins >= 6
