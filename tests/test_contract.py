import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from prompted_explore.guidance.contract import ContractError, contract_json_schema, format_answer, parse_answer

GRASP = '{"u":1,"x":0.65,"y":0.02,"z":0.025,"yaw":0.3}'
PUSH = '{"u":0,"x":0.72,"y":-0.05,"direction":-2.8,"length":0.1}'


def test_parses_both_primitives():
    g = parse_answer(GRASP)
    assert g.name == "grasp" and g.params == {"x": 0.65, "y": 0.02, "z": 0.025, "yaw": 0.3}
    p = parse_answer(PUSH)
    assert p.name == "push" and p.params["direction"] == -2.8


@pytest.mark.parametrize(
    "text",
    [
        f"```json\n{GRASP}\n```",
        f"Sure! Here is the action: {GRASP} It grasps the target.",
        f'{{"note": "thinking"}} then {GRASP}',
        GRASP.replace("}", ',"reason":"the target is free"}'),
        f" {GRASP}\n{PUSH}",  # the first object with u wins
    ],
)
def test_tolerates_text_around_the_object(text):
    assert parse_answer(text).name == "grasp"


@pytest.mark.parametrize(
    "text, match",
    [
        ("", "empty"),
        ("grasp the red block", "no JSON object"),
        ('{"x": 0.6}', "no JSON object"),
        ('{"u":1,"x":0.65,"y":0.02,"z":0.025}', "yaw"),
        ('{"u":1,"x":"0.65","y":0.02,"z":0.025,"yaw":0.3}', "'x'"),  # numbers are never coerced
        ('{"u":1,"x":NaN,"y":0.02,"z":0.025,"yaw":0.3}', "non-finite"),
        ('{"u":1,"x":Infinity,"y":0.02,"z":0.025,"yaw":0.3}', "non-finite"),
        ('{"u":2,"x":0.6,"y":0.0,"z":0.02,"yaw":0}', "'u'"),
        ('{"u":true,"x":0.6,"y":0.0,"z":0.02,"yaw":0}', "'u'"),
        ('{"u":"1","x":0.6,"y":0.0,"z":0.02,"yaw":0}', "'u'"),
        ('{"u":0,"x":0.6,"y":0.0,"z":0.02,"yaw":0}', "direction"),  # push needs its own parameters
        ('{"u":1,"x":0.65,"y":0.02,"z":0.025,"yaw":0.3', "no JSON object"),  # truncated: not repaired
    ],
)
def test_rejects_with_a_reason(text, match):
    with pytest.raises(ContractError, match=match):
        parse_answer(text)


@given(st.text(max_size=300))
@settings(max_examples=400, deadline=None)
def test_arbitrary_text_returns_or_raises_contract_error(text):
    try:
        prim = parse_answer(text)
    except ContractError:
        return
    assert all(math.isfinite(v) for v in prim.params.values())


json_values = st.recursive(
    st.none() | st.booleans() | st.integers(-5, 5) | st.floats(allow_nan=True, allow_infinity=True) | st.text(max_size=5),
    lambda c: st.lists(c, max_size=3) | st.dictionaries(st.sampled_from(["u", "x", "y", "z", "yaw", "direction", "length", "r"]), c, max_size=7),
    max_leaves=12,
)


@given(json_values, st.text(max_size=20), st.text(max_size=20))
@settings(max_examples=400, deadline=None)
def test_structured_fuzz_never_invents_numbers(value, before, after):
    text = before + json.dumps(value) + after
    try:
        prim = parse_answer(text)
    except ContractError:
        return
    # whatever parsed was literally present: every parameter equals a number in the text's object
    obj = next(o for o in _objects_with_u(text))
    for k, v in prim.params.items():
        assert obj[k] == v


def _objects_with_u(text):
    dec = json.JSONDecoder()
    i = text.find("{")
    while i != -1:
        try:
            o, _ = dec.raw_decode(text, i)
            if isinstance(o, dict) and "u" in o:
                yield o
        except json.JSONDecodeError:
            pass
        i = text.find("{", i + 1)


def test_schema_and_format_agree():
    schema = contract_json_schema()
    assert [s["properties"]["u"]["enum"] for s in schema["oneOf"]] == [[1], [0]]
    prim = parse_answer(PUSH)
    assert parse_answer(format_answer(prim)) == prim
