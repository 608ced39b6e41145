import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from prompted_explore.envs.scene import (
    LEVELS,
    Block,
    Scene,
    SceneFileError,
    SceneSampler,
    blocked_sides,
    load_scene,
    load_scene_dir,
    save_scene,
    scene_from_dict,
    scene_occlusion,
)
from prompted_explore.envs.settings import default_env_config

SCENES = Path(__file__).resolve().parents[1] / "experiments" / "scenes"


DEFAULTS = default_env_config()  # conf/env/push_grasp.yaml

def _target(**kw):
    d = {"size": [0.05, 0.05, 0.05], "position": [0.65, 0.0], "yaw": 0.0, "target": True}
    d.update(kw)
    return d


def _scene(*blocks):
    return {"format": "prompted-explore/scene-v1", "blocks": list(blocks)}


@pytest.mark.parametrize("level", LEVELS)
def test_sampler_produces_requested_level(level):
    sampler = SceneSampler(DEFAULTS.sampler, DEFAULTS.occlusion)
    rng = np.random.default_rng(7)
    for _ in range(15):
        scene = sampler.sample(rng, level)
        assert scene_occlusion(scene) == level
        assert sum(b.target for b in scene.blocks) == 1


def test_sampler_is_seeded():
    a = SceneSampler(DEFAULTS.sampler, DEFAULTS.occlusion).sample(np.random.default_rng(3))
    b = SceneSampler(DEFAULTS.sampler, DEFAULTS.occlusion).sample(np.random.default_rng(3))
    assert a == b


def test_blocked_side_geometry():
    t = Block((0.05, 0.05, 0.05), (0.65, 0.0), 0.0, True)
    occ = DEFAULTS.occlusion
    near = Block((0.03, 0.06, 0.05), (0.65 + 0.025 + 0.01 + 0.015, 0.0), 0.0)  # 1 cm from +x face
    far = Block((0.03, 0.06, 0.05), (0.65 + 0.025 + 0.06 + 0.015, 0.0), 0.0)  # 6 cm from +x face
    assert blocked_sides(t, [near], occ) == [True, False, False, False]
    assert blocked_sides(t, [far], occ) == [False, False, False, False]
    rotated = Block((0.05, 0.05, 0.05), (0.65, 0.0), math.pi / 2, True)
    assert blocked_sides(rotated, [near], occ) == [False, False, False, True]


def test_file_round_trip(tmp_path):
    scene = SceneSampler(DEFAULTS.sampler, DEFAULTS.occlusion).sample(np.random.default_rng(1), "high", name="x")
    for suffix in (".yaml", ".json"):
        path = tmp_path / f"s{suffix}"
        save_scene(scene, path)
        back = load_scene(path)
        assert back.occlusion == "high"
        assert len(back.blocks) == len(scene.blocks)
        for a, b in zip(scene.blocks, back.blocks):
            assert a.position == pytest.approx(b.position, abs=1e-5)
            assert a.size == pytest.approx(b.size, abs=1e-5)


@pytest.mark.parametrize(
    "data, field",
    [
        (_scene({"position": [0.65, 0.0], "target": True}), "blocks[0].size"),
        (_scene(_target(size=[0.05, 0.05])), "blocks[0].size"),
        (_scene(_target(size=[0.05, 0.05, 0.5])), "blocks[0].size"),
        (_scene(_target(yaw=float("nan"))), "blocks[0].yaw"),
        (_scene(_target(colour=[1, 0, 0, 1])), "blocks[0].colour"),
        (_scene(_target(color=[2, 0, 0, 1])), "blocks[0].color"),
        ({"blocks": [_target()]}, "format"),
        (_scene(_target(), _target(position=[0.72, 0.0])), "blocks"),
        (_scene(_target(target=False)), "blocks"),
        (_scene(_target(), {"size": [0.05, 0.05, 0.05], "position": [0.66, 0.0]}), "blocks[1].position"),
        (_scene(_target(position=[2.0, 0.0])), "blocks[0].position"),
        ({**_scene(_target()), "occlusion": "high"}, "occlusion"),
    ],
)
def test_malformed_scene_names_the_field(data, field):
    with pytest.raises(SceneFileError) as err:
        scene_from_dict(data, "bad.yaml")
    assert f"field '{field}" in str(err.value)
    assert "bad.yaml" in str(err.value)


def test_unparseable_file_is_a_scene_error(tmp_path):
    p = tmp_path / "broken.json"
    p.write_text("{not json")
    with pytest.raises(SceneFileError, match="not valid JSON"):
        load_scene(p)
    p2 = tmp_path / "list.yaml"
    p2.write_text(yaml.safe_dump([1, 2]))
    with pytest.raises(SceneFileError, match="broken|list.yaml"):
        load_scene(p2)


def test_shipped_evaluation_set():
    scenes = load_scene_dir(SCENES)
    for level in LEVELS:
        mine = [s for s in scenes if s.occlusion == level]
        assert len(mine) >= 10, level
        for s in mine:
            assert scene_occlusion(s) == level  # the declared level matches the geometry
    assert json.dumps([s.name for s in scenes])  # names are set from the files
    assert isinstance(scenes[0], Scene)
