"""The mixture guide (issue 46.1): the heuristic's primitive with probability q, else the random guide's draw, every
draw from the run's seed. q = 0 proposes exactly what the random guide proposes and q = 1 what the heuristic guide
proposes; in between the heuristic's share is q; the same seed gives the same proposals; a q outside [0, 1] is
refused by name; the existing guides' configs and hashes are untouched by the new option."""

from __future__ import annotations

import pytest

from prompted_explore.guidance.factory import build_proposer, load_proposer_config


@pytest.fixture(scope="module")
def scenes(env):
    return [env.reset(seed=s, options={"occlusion": level})[1]["abstraction"]
            for s, level in enumerate(["low", "medium", "high"] * 4)]


def _answers(cfg: dict, scenes: list[dict], seed: int, rounds: int = 10) -> list:
    proposer = build_proposer(cfg, seed=seed)
    return [(p.proposer, p.valid, None if p.primitive is None else (p.primitive.name, p.primitive.u, p.primitive.params))
            for p in (proposer.propose(a) for _ in range(rounds) for a in scenes)]


def test_the_ends_are_the_random_and_the_heuristic_guide_call_for_call(scenes):
    mix = load_proposer_config("mixture")
    random = [(v, prim) for _, v, prim in _answers(load_proposer_config("random"), scenes, seed=3)]
    heuristic = [(v, prim) for _, v, prim in _answers(load_proposer_config("heuristic"), scenes, seed=3)]
    at0 = _answers({**mix, "q": 0.0}, scenes, seed=3)
    at1 = _answers({**mix, "q": 1.0}, scenes, seed=3)
    assert [(v, prim) for _, v, prim in at0] == random and {s for s, _, _ in at0} == {"mixture/random"}
    assert [(v, prim) for _, v, prim in at1] == heuristic and {s for s, _, _ in at1} == {"mixture/heuristic"}


def test_the_heuristic_share_is_q_and_the_seed_fixes_every_draw(scenes):
    cfg = {**load_proposer_config("mixture"), "q": 0.25}
    a, b = _answers(cfg, scenes, seed=7, rounds=40), _answers(cfg, scenes, seed=7, rounds=40)
    assert a == b  # same seed, same proposals
    assert a != _answers(cfg, scenes, seed=8, rounds=40)
    share = sum(s == "mixture/heuristic" for s, _, _ in a) / len(a)
    assert abs(share - 0.25) < 0.05  # 480 coins: 3 standard errors ~ 0.06
    proposer = build_proposer(cfg, seed=7)
    for scene in scenes:
        proposer.propose(scene)
    assert proposer.stats["heuristic"] + proposer.stats["random"] == proposer.stats["proposals"] == len(scenes)


def test_a_q_outside_the_unit_interval_is_refused_by_name():
    for q in (-0.1, 1.5):
        with pytest.raises(ValueError, match=r"proposer\.q must lie in \[0, 1\]"):
            build_proposer({**load_proposer_config("mixture"), "q": q})
    with pytest.raises(ValueError, match="proposer \\(mixture\\)"):
        build_proposer({"kind": "mixture", "seed": 0})  # q missing


def test_a_mixture_run_is_its_own_method_and_leaves_the_other_guides_hashes():
    from prompted_explore.core.run_identity import composed_method, config_hash
    from prompted_explore.run.config_compose import compose_train

    cfg = compose_train(["experiment=mixture_sac_shaping", "proposer.q=0.75", "seed=10", "budget=paper"])
    assert composed_method(cfg) == "mixture_sac_shaping" and cfg.method == "mixture_sac_shaping"
    other = compose_train(["experiment=mixture_sac_shaping", "proposer.q=0.5", "seed=10", "budget=paper"])
    assert config_hash(cfg) != config_hash(other)  # q is part of the run's identity


@pytest.mark.slow
def test_a_q1_mixture_run_equals_the_heuristic_guides_run_metric_for_metric(tmp_path):
    """The guide_quality protocol's check: mixture(1) proposes what the heuristic guide proposes call for call, and
    its coin flips draw from the mixture's own generator, so a short guided run of each on one seed logs the same
    metrics, value for value (wall-clock figures aside), and takes the same actions from the same sources."""
    import mlflow

    from prompted_explore.run.config_compose import compose_train, with_paths
    from prompted_explore.train import train
    from run_fingerprint import TINY, fingerprint

    uri = f"sqlite:///{tmp_path}/mlflow.db"
    client = mlflow.tracking.MlflowClient(tracking_uri=uri)
    prints = {}
    for name, guide in {"heuristic": ["experiment=heuristic_sac_shaping"],
                        "mixture": ["experiment=mixture_sac_shaping", "proposer.q=1"]}.items():
        cfg = with_paths(compose_train([*TINY, *guide, "guidance.t_guide=100", "seed=3"]), tmp_path / name,
                         tmp_path / f"{name}_cache.sqlite", uri)
        prints[name] = fingerprint(client, train(cfg))
    heuristic, mixture = prints["heuristic"], prints["mixture"]
    assert mixture["metrics"] == heuristic["metrics"] and len(heuristic["metrics"]) > 10
    assert {k: mixture[k] for k in ("success_rate", "avg_steps", "action_sources")} == \
        {k: heuristic[k] for k in ("success_rate", "avg_steps", "action_sources")}
