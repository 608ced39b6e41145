"""The environment's values live once, in conf/env/push_grasp.yaml: the env's dataclasses have no defaults, a bare
gymnasium.make gives the env a Hydra run trains on, and moving the values out of the dataclasses changed no run's
config hash (core/run_identity.IMPLICIT_ENV_UNTIL_2026_12_17)."""

from __future__ import annotations

import dataclasses

import gymnasium as gym
import pytest
from omegaconf import OmegaConf

from prompted_explore.core.env_settings import default_env_settings, env_settings
from prompted_explore.core.run_identity import IMPLICIT_ENV_UNTIL_2026_12_17, config_hash, identity
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.settings import GROUPS, EnvConfig, build_env_config, default_env_config
from prompted_explore.run.config_compose import compose_train


def test_no_env_dataclass_has_a_default_of_its_own():
    for cls in (EnvConfig, *GROUPS.values()):
        with_default = [f.name for f in dataclasses.fields(cls)
                        if f.default is not dataclasses.MISSING or f.default_factory is not dataclasses.MISSING]
        assert not with_default, f"{cls.__name__} keeps defaults for {with_default}: they belong in conf/env/"


def test_a_bare_env_is_the_env_a_hydra_run_trains_on():
    run_env = build_env_config(OmegaConf.to_container(compose_train([]).env, resolve=True))
    assert default_env_config() == run_env
    bare = gym.make("PushGrasp-v0").unwrapped
    try:
        assert bare.cfg == run_env
        assert bare.cfg.action.frame == "target" and bare.cfg.observation.sides is True  # the calibrated env
    finally:
        bare.close()


@pytest.mark.parametrize("name", ["push_grasp_world", "push_grasp_close", "push_grasp_offset", "push_grasp_polar"])
def test_named_envs_read_as_hydra_composes_them(name):
    assert env_settings(name) == OmegaConf.to_container(compose_train([f"env={name}"]).env, resolve=True)


def test_a_setting_missing_from_the_file_or_unknown_to_the_env_is_named():
    settings = default_env_settings()
    del settings["robot"]["finger_force"]
    assert build_env_config(settings).robot.finger_force == 8.0  # a caller's partial config lies over the file
    from prompted_explore.envs import settings as module

    with pytest.raises(ValueError, match=r"lack robot\.finger_force"):
        module._typed(settings)
    with pytest.raises(ValueError, match="unknown robot option"):
        PushGraspEnv(robot={"finger_forse": 9.0})
    with pytest.raises(ValueError, match="no environment 'push_grasp_wrld'"):
        env_settings("push_grasp_wrld")


def test_moving_the_values_into_the_yaml_kept_every_hash_and_a_changed_value_still_counts():
    base = compose_train(["experiment=sac_shaping"])
    env = identity(base)["env"]
    for group, implicit in IMPLICIT_ENV_UNTIL_2026_12_17.items():  # as before: none of them in the identity
        if isinstance(implicit, dict):
            assert not set(implicit) & set(env.get(group, {})), group
        else:
            assert group not in env
    assert config_hash(compose_train(["experiment=sac_shaping", "env.robot.finger_force=8.0"])) == config_hash(base)
    changed = compose_train(["experiment=sac_shaping", "env.robot.finger_force=9.0"])
    assert config_hash(changed) != config_hash(base)
    assert identity(changed)["env"]["robot"] == {"finger_force": 9.0}
