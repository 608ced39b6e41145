import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from prompted_explore.envs.primitive_schema import (
    ACTION_DIM,
    GRASP,
    PUSH,
    Primitive,
    action_to_primitive,
    primitive_to_action,
    schema_dict,
)

finite = st.floats(-1.0, 1.0, allow_nan=False)


def test_u_threshold_selects_primitive():
    a = np.zeros(ACTION_DIM)
    a[0] = 0.0  # u = 0.5 -> grasp
    assert action_to_primitive(a).name == "grasp"
    a[0] = -0.001  # u just below 0.5 -> push
    assert action_to_primitive(a).name == "push"


def test_heads_map_to_physical_ranges():
    lo = action_to_primitive(np.r_[1.0, -np.ones(8)])
    hi = action_to_primitive(np.r_[1.0, np.ones(8)])
    for p in GRASP.params:
        assert lo.params[p.name] == pytest.approx(p.low)
        assert hi.params[p.name] == pytest.approx(p.high)
    push = action_to_primitive(np.r_[-1.0, np.zeros(4), np.ones(4)])
    for p in PUSH.params:
        assert push.params[p.name] == pytest.approx(p.high)


@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False), min_size=ACTION_DIM, max_size=ACTION_DIM))
@settings(max_examples=200, deadline=None)
def test_out_of_range_is_clipped(values):
    a = np.array(values)
    assert action_to_primitive(a) == action_to_primitive(np.clip(a, -1, 1))


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_action_raises(bad):
    a = np.zeros(ACTION_DIM)
    a[3] = bad
    with pytest.raises(ValueError, match="NaN or inf"):
        action_to_primitive(a)


def test_wrong_shape_raises():
    with pytest.raises(ValueError, match="entries"):
        action_to_primitive(np.zeros(4))


@given(st.lists(finite, min_size=ACTION_DIM, max_size=ACTION_DIM))
@settings(max_examples=200, deadline=None)
def test_round_trip(values):
    a = np.array(values, dtype=np.float64)
    prim = action_to_primitive(a)
    back = action_to_primitive(primitive_to_action(prim))
    assert back.name == prim.name
    for k, v in prim.params.items():
        assert back.params[k] == pytest.approx(v, abs=1e-5)


def test_primitive_requires_exact_parameters():
    with pytest.raises(ValueError, match="needs parameters"):
        Primitive("grasp", {"x": 0.6, "y": 0.0, "z": 0.02})


def test_schema_dict_lists_units_and_ranges():
    d = schema_dict()
    assert d["grasp"]["u"] == 1 and d["push"]["u"] == 0
    assert d["push"]["params"]["length"]["unit"] == "m"
    assert d["grasp"]["params"]["yaw"]["max"] == pytest.approx(math.pi / 2)
