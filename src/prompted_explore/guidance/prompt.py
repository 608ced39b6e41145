"""Prompt construction (Fig. 2): static part first (contract, constraints, examples), then the scene.

A prompt is two messages: a *system* message that never changes within a run — the task, the goal
g, the action schema and output contract, the reasoning budget and few-shot examples — and a *user*
message holding the current scene abstraction xi(s_t) rendered as text. Keeping everything static in
front lets a local backend reuse its KV cache for the whole prefix, so only the scene is evaluated.
Templates are versioned YAML files under ``conf/prompt/``; the renderer they name turns xi(s) into text.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import yaml

from prompted_explore.core.project import CONF
from prompted_explore.envs.primitive_schema import schema_dict
from prompted_explore.guidance.contract import format_answer, parse_answer
from prompted_explore.guidance.heuristic import fallback_grasp, grasp_candidates, push_candidates
from prompted_explore.guidance.validator import Validator

PROMPT_DIR = CONF / "prompt"


def _f(v: float) -> str:
    return f"{v:.3f}".rstrip("0").rstrip(".") if abs(v) >= 1e-4 else "0"


_CHECK = Validator()  # the proposers' validator (default config, guidance.factory): candidates it rejects are never shown


def _acceptable(prims: list, ab: dict, digits: int = 2) -> list:
    """The candidates as written in the prompt (rounded to ``digits``) that the validator accepts."""
    rounded = [parse_answer(format_answer(p, digits)) for p in prims]
    return [p for p in rounded if _CHECK.check(p, ab).valid]


def _last_action(ab: dict) -> str:
    last = ab["last_actions"][0] if ab["last_actions"] else None
    if last is None:
        return "none"
    if last["primitive"] == "grasp":
        return "grasp held" if last["outcome"]["held"] else "grasp failed"
    return "push moved" if last["outcome"]["blocks_moved"] else "push missed"


def render_compact(ab: dict) -> str:
    """Few tokens, grounded options: the target, which sides are blocked, one grasp and one push
    written out as contract JSON. A small model decides the mode and copies the numbers. Only
    candidates the validator accepts are offered (a copied candidate must not be refused)."""
    t = ab["target"]
    if t is None:
        return "target: gone\n"
    blocked = [s["side"] for s in t["sides"] if s["blocked"]]
    grasps = _acceptable(grasp_candidates(ab), ab)
    grasp = grasps[0] if grasps else next(iter(_acceptable([fallback_grasp(ab)], ab)), None)
    pushes = _acceptable(push_candidates(ab), ab)
    lines = [
        f"blocked sides {len(blocked)}/4, last {_last_action(ab)}",
        f"grasp {'free' if grasps else 'blocked'}: {format_answer(grasp, 2) if grasp else 'none'}",
        f"push: {format_answer(pushes[0], 2) if pushes else 'none'}",
    ]
    return "\n".join(lines) + "\n"


GEOMETRY_NEIGHBOURS = 3  # the nearest blocks a geometry prompt lists


def _d2(v: float) -> str:
    """Two decimals, never "-0.00"."""
    text = f"{v:.2f}"
    return "0.00" if text == "-0.00" else text


def render_geometry(ab: dict) -> str:
    """The scene abstraction in compact text and **no ready answers** (issue 25.3's third arm): the target's pose
    and size, each side's state (blocked, gap, outward normal), the closing yaws xi(s) reports free, the nearest
    blocks and the last action — what the heuristic reads, but none of the grasp or push it computes from it, and no
    rule: the model must turn the geometry into a primitive itself. Metres and radians, 2 decimals."""
    t = ab["target"]
    if t is None:
        return "target: gone\n"
    x, y = t["position"]
    sides = "; ".join(f"{s['side']} {'blocked' if s['blocked'] else 'free'} gap {_d2(s['gap'])} normal {_d2(s['normal_yaw'])}"
                      for s in t["sides"])
    yaws = ", ".join(_d2(v) for v in t["free_grasp_yaws"]) or "none"
    near = sorted((b for b in ab["blocks"] if not b["target"]), key=lambda b: b["distance_to_target"])
    blocks = "; ".join(f"{_d2(b['position'][0])} {_d2(b['position'][1])}" for b in near[:GEOMETRY_NEIGHBOURS]) or "none"
    size = " ".join(_d2(v) for v in t["size"])
    lines = [
        f"target x {_d2(x)} y {_d2(y)} yaw {_d2(t['yaw'])} size {size}",
        f"sides: {sides}",
        f"free grasp yaws: {yaws}",
        f"nearest blocks: {blocks}",
        f"last {_last_action(ab)}",
    ]
    return "\n".join(lines) + "\n"


def render_full(ab: dict) -> str:
    """Everything in xi(s) as compact JSON, for models that reason over geometry themselves."""
    return json.dumps(ab, separators=(",", ":")) + "\n"


RENDERERS: dict[str, Callable[[dict], str]] = {"compact": render_compact, "full": render_full,
                                               "geometry": render_geometry}

# The words the renderers write besides numbers and the template's own text, in context; the embedded
# model's pruned vocabulary (guidance.embedded.pruned_vocab) keeps their tokens (PromptTemplate.vocabulary_text).
# A scene with a token outside it still works (the full model answers that call), only slower.
# tests/test_pruned_vocab.py checks that real scenes stay inside.
RENDERER_PHRASES = {
    "compact": (
        "target: gone\n",
        "blocked sides 4/4, last none\nlast grasp held\nlast grasp failed\nlast push moved\nlast push missed\n",
        "grasp free: {}\ngrasp blocked: {}\ngrasp blocked: none\npush: none\n",
    ),
    "geometry": (
        "target: gone\n",
        "last none\nlast grasp held\nlast grasp failed\nlast push moved\nlast push missed\n",
        "sides: +x blocked gap 0.01 normal -0.59; +y free gap 0.2 normal 0.98; -x blocked; -y free\n",
        "free grasp yaws: none\nnearest blocks: none\n",
    ),
    "full": (),  # JSON of xi(s): its keys are outside the pruned vocabulary anyway (the full model answers)
}


@dataclass(frozen=True)
class PromptTemplate:
    name: str
    version: int
    renderer: str
    system: str  # may use {schema}
    user: str  # must use {scene}
    examples: tuple[tuple[str, str], ...] = ()

    @classmethod
    def load(cls, name_or_path: str | Path) -> PromptTemplate:
        path = Path(name_or_path)
        if not path.suffix:
            path = PROMPT_DIR / f"{name_or_path}.yaml"
        try:
            data = yaml.safe_load(path.read_text())
        except OSError as err:
            raise ValueError(f"prompt template {name_or_path!r}: cannot read {path}: {err}") from None
        missing = {"name", "version", "renderer", "system", "user"} - set(data or {})
        if missing:
            raise ValueError(f"prompt template {path}: missing field(s) {sorted(missing)}")
        if data["renderer"] not in RENDERERS:
            raise ValueError(f"prompt template {path}: unknown renderer {data['renderer']!r}; known {sorted(RENDERERS)}")
        if "{scene}" not in data["user"]:
            raise ValueError(f"prompt template {path}: 'user' must contain {{scene}}")
        examples = tuple((e["scene"], e["answer"]) for e in data.get("examples", []))
        return cls(data["name"], int(data["version"]), data["renderer"], data["system"], data["user"], examples)

    @property
    def id(self) -> str:
        return f"{self.name}@v{self.version}"

    def static_text(self) -> str:
        schema = json.dumps(schema_dict(), separators=(",", ":"))
        text = self.system.replace("{schema}", schema)
        for scene, answer in self.examples:
            # the answer follows the user text after one space, exactly as a model continues it
            text += "\n" + self.user.replace("{scene}", scene.rstrip("\n") + "\n") + " " + answer + "\n"
        return text

    def vocabulary_text(self) -> bytes:
        """Every text this template's prompts are made of: its static part as the model sees it (schema
        filled in, examples), its user text and the renderers' words. The embedded model's pruned vocabulary
        is built from it, so it belongs to this template alone: adding or editing another template under
        conf/prompt/ leaves this one's vocabulary, hence its answers, unchanged."""
        return "\n".join([self.static_text(), self.user, *RENDERER_PHRASES[self.renderer]]).encode()

    def messages(self, abstraction: dict) -> list[dict]:
        scene = RENDERERS[self.renderer](abstraction)
        return [
            {"role": "system", "content": self.static_text()},
            {"role": "user", "content": self.user.replace("{scene}", scene)},
        ]


def flatten(messages: list[dict]) -> str:
    """Chat messages -> one completion prompt for a *base* model (static system text first): what the
    embedded model and a server's text-completion endpoint are given."""
    return "".join(m["content"] if m["role"] != "assistant" else m["content"] + "\n" for m in messages)


def prompt_hash(messages: list[dict]) -> str:
    return hashlib.sha256(json.dumps(messages, sort_keys=True).encode()).hexdigest()[:16]
