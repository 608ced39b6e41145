"""Proposal records carry the target's pose, and experiments/diagnostics/proposal_reach.py counts the
proposals the env's action frame cannot reach — checked against real scenes and the real frame."""

import dataclasses
import importlib.util
import json
import math
from pathlib import Path

import pytest

from prompted_explore.envs.action_frame import TargetPose
from prompted_explore.envs.primitive_schema import Primitive
from prompted_explore.guidance.heuristic import push_candidates
from prompted_explore.guidance.proposers import HeuristicProposer

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("proposal_reach", ROOT / "experiments/diagnostics/proposal_reach.py")
proposal_reach = importlib.util.module_from_spec(spec)
spec.loader.exec_module(proposal_reach)


@pytest.fixture(scope="module")
def high(env):
    """A high pocket with a clearing push (seed searched, deterministic)."""
    for seed in range(50):
        info = env.reset(seed=seed, options={"occlusion": "high"})[1]
        if not info["abstraction"]["target"]["free_grasp_yaws"] and push_candidates(info["abstraction"]):
            return info["abstraction"]
    pytest.fail("no high pocket with a clearing push in 50 seeds")


def _target(abstraction) -> TargetPose:
    t = abstraction["target"]
    return TargetPose(t["position"][0], t["position"][1], t["yaw"])


def test_records_carry_the_target_pose_the_proposal_was_made_for(tmp_path, high):
    prop = HeuristicProposer(log_path=tmp_path / "p.jsonl")
    prop.propose(high)
    prop.close()
    rec = json.loads((tmp_path / "p.jsonl").read_text().splitlines()[0])
    assert rec["target_pose"] == [*high["target"]["position"], high["target"]["yaw"]]
    assert rec["primitive"]["name"] == "push"


def test_the_heuristic_push_is_within_reach_and_round_trips(high):
    frame = proposal_reach.frame_from_env_config(ROOT / "conf/env/push_grasp.yaml")
    assert (frame.cfg.frame, frame.cfg.push_start) == ("target", "polar")  # the default config's frame
    push, target = push_candidates(high)[0], _target(high)
    assert max(abs(v) for v in frame.unclipped_head(push, target)) <= 1.0
    back = frame.to_primitive(frame.to_action(push, target), target)
    for k in ("x", "y", "direction", "length"):  # usable: the action executes the proposed push
        assert back.params[k] == pytest.approx(push.params[k], abs=2e-3)


def test_pushes_and_grasps_beyond_the_frame_are_counted_by_component(high):
    frame = proposal_reach.frame_from_env_config(ROOT / "conf/env/push_grasp.yaml")
    push, (tx, ty, tyaw) = push_candidates(high)[0], high["target"]["position"] + [high["target"]["yaw"]]
    ang = math.atan2(push.params["y"] - ty, push.params["x"] - tx)
    far = dataclasses.replace(push, params={**push.params, "x": tx + 0.2 * math.cos(ang), "y": ty + 0.2 * math.sin(ang)})
    wide = Primitive("grasp", {"x": tx + 0.06, "y": ty, "z": 0.03, "yaw": tyaw})
    near = Primitive("grasp", {"x": tx + 0.01, "y": ty, "z": 0.03, "yaw": tyaw})
    pose = [tx, ty, tyaw]
    records = [{"valid": True, "primitive": {"name": p.name, "params": p.params}, "target_pose": pose}
               for p in (push, far, wide, near)]
    records.append({"valid": False, "primitive": None, "target_pose": pose})  # not executed: not counted
    res = proposal_reach.count(records, frame)
    assert res["push"]["valid"] == 2 and res["push"]["beyond"] == 1
    assert dict(res["push"]["components"]) == {"distance": 1}
    assert res["grasp"]["valid"] == 2 and res["grasp"]["beyond"] == 1
    assert dict(res["grasp"]["components"]) == {"x offset": 1}


def test_a_partial_last_line_is_skipped_and_counted(tmp_path):
    path = tmp_path / "proposals.jsonl"
    rec = {"valid": True, "primitive": None, "target_pose": None}
    path.write_text(json.dumps(rec) + "\n" + json.dumps(rec)[:17])  # a run killed mid-write
    records, bad = proposal_reach.read_records(path)
    assert (len(records), bad) == (1, 1)
    out = tmp_path / "out"
    proposal_reach.main(["--proposals", str(path), "--out", str(out)])
    assert json.loads((out / "meta.json").read_text())["unreadable_lines"] == {str(path): 1}
