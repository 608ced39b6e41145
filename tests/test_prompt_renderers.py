"""The scene renderers: the compact prompt hands the model the heuristic's grasp and push; the geometry prompt (issue
25.3's arm without ready answers) gives the same scene's geometry and no primitive at all."""

import pytest

from prompted_explore.envs.scene import LEVELS
from prompted_explore.guidance.contract import format_answer
from prompted_explore.guidance.heuristic import heuristic_primitive
from prompted_explore.guidance.prompt import RENDERER_PHRASES, PromptTemplate, render_compact, render_geometry


@pytest.fixture(scope="module")
def scenes(env):
    return [env.reset(seed=300 + i, options={"occlusion": lv})[1]["abstraction"] for lv in LEVELS for i in range(3)]


def test_the_geometry_prompt_holds_the_geometry_and_no_ready_answer(scenes):
    for ab in scenes:
        text = render_geometry(ab)
        t = ab["target"]
        assert '{"u"' not in text and "grasp free" not in text and "push:" not in text  # no candidate, no rule
        assert f"target x {t['position'][0]:.2f} y {t['position'][1]:.2f}" in text.replace("-0.00", "0.00")
        assert text.count(" gap ") == 4 and text.count("normal") == 4
        assert ("free grasp yaws: none" in text) == (not t["free_grasp_yaws"])
        assert text.count(";", text.index("nearest blocks:")) <= 2  # at most three neighbours
        assert "-0.00" not in text
        # the compact prompt of the same scene does hand over the heuristic's choice (as written there)
        rule = heuristic_primitive(ab)
        assert format_answer(rule, 2) in render_compact(ab) or rule.name == "grasp"  # a fallback grasp is not offered


def test_a_gone_target_and_the_templates_vocabulary(scenes):
    assert render_geometry({"target": None}) == "target: gone\n"
    tpl = PromptTemplate.load("geometry_v1")
    assert tpl.renderer == "geometry" and len(tpl.examples) == 5
    vocab = tpl.vocabulary_text().decode()
    assert all(p in vocab for p in RENDERER_PHRASES["geometry"]) and "grasp free" not in vocab
    user = tpl.messages(scenes[0])[1]["content"]
    assert user.startswith("target x ") and user.endswith("answer:")


def test_the_geometry_experiment_is_llm_sac_shaping_with_the_geometry_prompt_only():
    from omegaconf import OmegaConf

    from prompted_explore.analysis.ablation import ABLATION
    from prompted_explore.run.config_compose import compose_train

    geo, llm = (OmegaConf.to_container(compose_train([f"experiment={m}", "seed=3"]), resolve=False)
                for m in ("geometry_sac_shaping", "llm_sac_shaping"))
    assert geo["proposer"]["prompt"] == "geometry_v1" and llm["proposer"]["prompt"] != "geometry_v1"
    assert {k for k in geo if geo[k] != llm[k]} == {"proposer"}  # the method name comes from the experiment choice
    assert {k for k in geo["proposer"] if geo["proposer"][k] != llm["proposer"][k]} == {"prompt"}
    assert "geometry_sac_shaping" in ABLATION  # make reproduce-table's ablation part runs it
