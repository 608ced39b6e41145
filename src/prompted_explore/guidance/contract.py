"""The LLM's output contract: one JSON object, binary ``u`` (1 = grasp, 0 = push), numeric parameters.

    {"u": 1, "x": 0.652, "y": 0.021, "z": 0.025, "yaw": 0.31}
    {"u": 0, "x": 0.731, "y": 0.045, "direction": -2.83, "length": 0.105}

Parsing is strict: the first JSON object in the text that carries ``u`` is taken (code fences or prose
around it are tolerated), it must have exactly the parameters of the primitive ``u`` selects as
finite JSON numbers (strings, NaN and missing keys are errors), and nothing is ever invented or
repaired. Extra keys (a "reason", say) are ignored, like any text justification.
"""

from __future__ import annotations

import json
import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, StrictFloat, StrictInt, ValidationError

from prompted_explore.envs.primitive_schema import GRASP, PUSH, Primitive


class ContractError(ValueError):
    """The text holds no object satisfying the output contract."""


class _Grasp(BaseModel):
    model_config = ConfigDict(extra="ignore", strict=True)
    u: Literal[1]
    x: StrictFloat | StrictInt
    y: StrictFloat | StrictInt
    z: StrictFloat | StrictInt
    yaw: StrictFloat | StrictInt


class _Push(BaseModel):
    model_config = ConfigDict(extra="ignore", strict=True)
    u: Literal[0]
    x: StrictFloat | StrictInt
    y: StrictFloat | StrictInt
    direction: StrictFloat | StrictInt
    length: StrictFloat | StrictInt


def _reject_constant(name: str):
    raise ContractError(f"non-finite number {name} in the answer")


def _objects(text: str):
    """Every JSON object that starts somewhere in ``text``, in order."""
    decoder = json.JSONDecoder(parse_constant=_reject_constant)
    i = text.find("{")
    while i != -1:
        try:
            obj, _ = decoder.raw_decode(text, i)
        except json.JSONDecodeError:
            obj = None
        except RecursionError:
            raise ContractError("answer nests too deeply") from None
        if isinstance(obj, dict):
            yield obj
        i = text.find("{", i + 1)


def parse_answer(text: str) -> Primitive:
    """The primitive in an LLM answer; raises :class:`ContractError` (and only that) otherwise."""
    if not isinstance(text, str) or not text.strip():
        raise ContractError("empty answer")
    for obj in _objects(text):
        if "u" not in obj:
            continue
        u = obj["u"]
        if isinstance(u, bool) or u not in (0, 1) or not isinstance(u, int):
            raise ContractError(f"'u' must be the integer 0 or 1, got {u!r}")
        model = _Grasp if u == 1 else _Push
        try:
            ans = model.model_validate(obj)
        except ValidationError as err:
            first = err.errors()[0]
            where = str(first["loc"][0]) if first["loc"] else "<root>"
            raise ContractError(f"field '{where}': {first['msg']}") from None
        spec = GRASP if u == 1 else PUSH
        params = {name: float(getattr(ans, name)) for name in spec.names}
        bad = [k for k, v in params.items() if not math.isfinite(v)]
        if bad:
            raise ContractError(f"non-finite parameter(s) {bad}")
        return Primitive(spec.name, params)
    raise ContractError("no JSON object with a 'u' key in the answer")


def contract_json_schema() -> dict:
    """JSON schema of the contract, for schema-constrained decoding (``response_format``)."""

    def shape(spec, u):
        props = {"u": {"type": "integer", "enum": [u]}}
        props.update({p.name: {"type": "number"} for p in spec.params})
        return {"type": "object", "properties": props, "required": ["u", *spec.names], "additionalProperties": False}

    return {"oneOf": [shape(GRASP, 1), shape(PUSH, 0)]}


def format_answer(prim: Primitive, digits: int = 3) -> str:
    """The compact JSON a perfect answer would be (used for few-shot examples)."""
    body = {"u": prim.u, **{k: round(v, digits) for k, v in prim.params.items()}}
    return json.dumps(body, separators=(",", ":"))
