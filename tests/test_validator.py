import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from prompted_explore.envs.primitive_schema import Primitive, action_to_primitive
from prompted_explore.envs.scene import SceneSampler
from prompted_explore.guidance.validator import RULES, Validator, ValidatorConfig

actions = st.lists(st.floats(-1, 1, allow_nan=False), min_size=9, max_size=9)


@given(actions)
@settings(max_examples=300, deadline=None)
def test_accepted_proposals_respect_every_limit(values):
    v = Validator()
    c = v.config
    prim = action_to_primitive(np.array(values))
    verdict = v(prim)
    assert verdict == v.check(prim)  # deterministic
    if verdict.valid:
        p = prim.params
        if prim.name == "grasp":
            assert c.grasp_x[0] + c.margin <= p["x"] <= c.grasp_x[1] - c.margin
            assert c.grasp_z[0] <= p["z"] <= c.grasp_z[1]
            assert c.reach[0] <= math.hypot(p["x"], p["y"]) <= c.reach[1]
        else:
            ex = p["x"] + p["length"] * math.cos(p["direction"])
            ey = p["y"] + p["length"] * math.sin(p["direction"])
            assert c.push_x[0] + c.margin <= ex <= c.push_x[1] - c.margin
            assert c.push_y[0] + c.margin <= ey <= c.push_y[1] - c.margin
    else:
        assert verdict.rule in RULES and verdict.message


@pytest.mark.parametrize(
    "prim, rule",
    [
        (Primitive("grasp", {"x": 0.65, "y": 0.0, "z": 0.025, "yaw": math.nan}), "finite"),
        (Primitive("grasp", {"x": 0.65, "y": 0.0, "z": 0.025, "yaw": 2.0}), "range"),
        (Primitive("grasp", {"x": 0.95, "y": 0.0, "z": 0.025, "yaw": 0.0}), "workspace"),
        (Primitive("grasp", {"x": 0.65, "y": 0.0, "z": 0.30, "yaw": 0.0}), "height"),
        (Primitive("grasp", {"x": 0.65, "y": 0.0, "z": 0.001, "yaw": 0.0}), "height"),
        (Primitive("push", {"x": 0.65, "y": 0.0, "direction": 0.0, "length": 0.5}), "range"),
        (Primitive("push", {"x": 0.74, "y": 0.0, "direction": 0.0, "length": 0.1}), "workspace"),
    ],
)
def test_each_rule_rejects_and_is_counted(prim, rule):
    v = Validator()
    verdict = v(prim)
    assert not verdict.valid and verdict.rule == rule
    assert v.rejections[rule] == 1 and v.summary()["rejected"] == 1


def test_reach_rule():
    v = Validator(ValidatorConfig(reach=(0.48, 0.70), grasp_x=(0.3, 0.9), grasp_y=(-0.5, 0.5)))
    assert v(Primitive("grasp", {"x": 0.74, "y": 0.2, "z": 0.03, "yaw": 0.0})).rule == "reach"
    assert v(Primitive("grasp", {"x": 0.40, "y": 0.0, "z": 0.03, "yaw": 0.0})).rule == "reach"


def test_push_starting_on_a_block_violates_clearance():
    ab = {"blocks": [{"id": 3, "position": [0.65, 0.0], "yaw": 0.0, "size": [0.05, 0.05, 0.05]}]}
    v = Validator()
    on = Primitive("push", {"x": 0.66, "y": 0.0, "direction": 0.5, "length": 0.05})
    beside = Primitive("push", {"x": 0.60, "y": 0.0, "direction": 0.0, "length": 0.05})
    assert v(on, ab).rule == "clearance"
    assert v(beside, ab).valid


def test_heuristic_proposals_on_sampled_scenes_are_valid(env):
    from prompted_explore.guidance.heuristic import heuristic_primitive

    v = Validator()
    rng = np.random.default_rng(0)
    for level in ("low", "medium", "high"):
        for i in range(8):
            _, info = env.reset(seed=int(rng.integers(1 << 30)), options={"occlusion": level})
            prim = heuristic_primitive(info["abstraction"])
            assert v(prim, info["abstraction"]).valid, (level, i, prim)
    assert SceneSampler  # the sampler stays importable from here
