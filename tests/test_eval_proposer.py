"""experiments/eval_proposer.py's training-like scene set: seeded, reproducible, and what training sees."""

import importlib.util
import json
from pathlib import Path

import yaml

from prompted_explore.envs.env import PushGraspEnv

SCRIPT = Path(__file__).resolve().parents[1] / "experiments" / "eval_proposer.py"


def _module():
    spec = importlib.util.spec_from_file_location("eval_proposer", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _twice(mod, states, seeds: tuple[int, int]) -> tuple[list, list]:
    """A scene set's (level, state as JSON) drawn twice, with these seeds, in the training action frame."""
    env = PushGraspEnv(config=yaml.safe_load(mod.TRAINING_ENV.read_text()))
    drawn = [[(lv, json.dumps(ab, sort_keys=True, default=str)) for lv, ab in states(env, 4, seed=s)] for s in seeds]
    env.close()
    return drawn[0], drawn[1]


def test_training_like_states_are_reproducible_states_with_history():
    mod = _module()
    first, again = _twice(mod, mod.training_like_states, (3, 3))
    assert first == again and [lv for lv, _ in first] == ["low"] * 4 + ["medium"] * 4 + ["high"] * 4
    states = [json.loads(a) for _, a in first]
    assert all(s["target"] is not None for s in states)  # never a terminal state: there is something to propose
    assert sum(len(s["last_actions"]) > 0 for s in states) >= 10  # a history, as during training


def test_the_heuristic_is_scored_on_both_sets_with_reasons(tmp_path):
    mod = _module()
    for scene_set in mod.SCENE_SETS:
        summary, rows = mod.evaluate("heuristic", mod.proposer_config("heuristic", None), 2, 0, tmp_path, scene_set)
        assert summary["n"] == 6 and sum(summary["reasons"].values()) == 6
        assert {r["scenes"] for r in rows} == {scene_set}
    assert "| heuristic [fresh] |" in mod.markdown({"heuristic [fresh]": summary})


def test_the_decision_set_is_fixed_and_scores_a_guide_by_what_its_proposal_does(tmp_path):
    """The guide-quality benchmark (issue 46.2): the same held-out decisions whatever the seed, all three levels,
    states after guided steps; the heuristic makes progress where the random guide does not, and the mixture at
    q = 0 is the random guide decision for decision."""
    mod = _module()
    first, again = _twice(mod, mod.decision_states, (0, 7))  # the set is fixed: the seed does not move it
    assert first == again and [lv for lv, _ in first] == ["low"] * 4 + ["medium"] * 4 + ["high"] * 4
    assert sum(len(json.loads(a)["last_actions"]) > 0 for _, a in first) >= 3  # guided steps before some decisions
    scored = {name: mod.evaluate(name, mod.proposer_config(name, None), 10, 0, tmp_path, "decisions")
              for name in ("heuristic", "random", "mixture@0")}
    (h, _), (r, r_rows), (m0, m_rows) = scored["heuristic"], scored["random"], scored["mixture@0"]
    assert m0["progress_pct"] == r["progress_pct"]
    assert h["n"] == 30 and h["progress_pct"] > 50 > r["progress_pct"]
    assert [(x["valid"], x["progress"], x["worse"]) for x in m_rows] == [(x["valid"], x["progress"], x["worse"]) for x in r_rows]
    table = mod.markdown({"heuristic [decisions]": h})
    assert "| heuristic [decisions] | 30 |" in table and "progress %" in table
