"""Eq. (1) against hand-computed values, and the wrapper's per-episode counters."""

import pytest

from first_setting import FIRST_SETTING
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.primitive_schema import Primitive, primitive_to_action
from prompted_explore.shaping import PushFirstConfig, PushFirstShaping, shaped_reward

# test numbers for the formula, not the project's values (those live in conf/shaping/, run.builders.shaping_config)
BASE = dict(lambda_0=0.2, tau_cut=3.0, n_push=2, kappa_0=0.02, kappa_tax=0.1, b_grasp=2, w_time=1.0, lambda_time=0.01,
            eta=1.0, t_max=10, w_ws=0.1, push_bonus="early")


def config(**over) -> PushFirstConfig:
    return PushFirstConfig(**{**BASE, **over})


CFG = config(lambda_0=0.3, tau_cut=4, n_push=2, kappa_0=0.05, kappa_tax=0.2, b_grasp=1, w_time=0.5,
             lambda_time=0.02, eta=2.0, t_max=10, w_ws=0.1)


@pytest.mark.parametrize(
    "args, expected",
    [
        # first push: bonus 0.3*(1-0/4)=0.3; time 0.5*(-0.02*(1+0))=-0.01
        (dict(r_task=0.0, is_push=True, tau=0, cnt_push=0, cnt_grasp=0, blocks_left_workspace=0), 0.29),
        # push at tau=2: bonus 0.3*(1-2/4)=0.15; time 0.5*(-0.02*(1+2*2/10))=-0.014
        (dict(r_task=0.0, is_push=True, tau=2, cnt_push=1, cnt_grasp=0, blocks_left_workspace=0), 0.136),
        # third push: no bonus left (cnt_push=2); one block out: -0.1; time at tau=3: -0.016
        (dict(r_task=0.0, is_push=True, tau=3, cnt_push=2, cnt_grasp=0, blocks_left_workspace=1), -0.116),
        # push after tau_cut: bonus weight 0
        (dict(r_task=0.0, is_push=True, tau=5, cnt_push=0, cnt_grasp=0, blocks_left_workspace=0), -0.02),
        # first grasp succeeds: 1 - 0.05 - 0.5*0.02*(1+2*1/10) = 0.938
        (dict(r_task=1.0, is_push=False, tau=1, cnt_push=0, cnt_grasp=0, blocks_left_workspace=0), 0.938),
        # second grasp: taxed (cnt_grasp >= B=1): -(0.05+0.2) - 0.5*0.02*(1+0.8) = -0.268
        (dict(r_task=0.0, is_push=False, tau=4, cnt_push=0, cnt_grasp=1, blocks_left_workspace=0), -0.268),
    ],
)
def test_eq1_hand_computed(args, expected):
    total, terms = shaped_reward(CFG, **args)
    assert total == pytest.approx(expected, abs=1e-9)
    assert total == pytest.approx(terms["r_task"] + terms["push_bonus"] - terms["grasp_cost"] + terms["time"] + terms["workspace"])


def test_wrapper_counts_per_episode_and_resets():
    env = PushFirstShaping(PushGraspEnv(config=FIRST_SETTING, max_primitives=5), CFG)
    air_push = primitive_to_action(Primitive("push", {"x": 0.55, "y": -0.2, "direction": 3.0, "length": 0.02}))
    env.reset(seed=0)
    r = [env.step(air_push)[1] for _ in range(3)]
    assert r[0] == pytest.approx(0.29)
    assert r[1] == pytest.approx(0.3 * 0.75 - 0.5 * 0.02 * 1.2)
    assert r[2] == pytest.approx(-0.5 * 0.02 * 1.4)  # the two early-push bonuses are spent
    env.reset(seed=1)
    assert env.step(air_push)[1] == pytest.approx(0.29)  # counters reset with the episode
    _, _, _, _, info = env.step(air_push)
    assert info["shaping"]["env_reward"] == 0.0 and info["shaping"]["r_task"] == 0.0
    env.close()


def test_bad_config_is_rejected():
    with pytest.raises(ValueError):
        config(tau_cut=0)


def test_unblocking_bonus_is_paid_only_for_a_push_that_frees_a_closing_axis():
    """push_bonus=unblocking (the goal-conditioned extension): the same w_push, but only for a push that
    leaves an ungraspable target graspable; Eq. (1)'s early bonus pays any push."""
    goal = config(lambda_0=0.2, tau_cut=3, n_push=1, push_bonus="unblocking")
    common = dict(r_task=0.0, is_push=True, tau=0, cnt_push=0, cnt_grasp=0, blocks_left_workspace=0)
    assert shaped_reward(goal, **common, unblocked=True)[1]["push_bonus"] == pytest.approx(0.2)
    assert shaped_reward(goal, **common, unblocked=False)[1]["push_bonus"] == 0.0
    assert shaped_reward(goal, **{**common, "cnt_push": 1}, unblocked=True)[1]["push_bonus"] == 0.0
    assert shaped_reward(config(lambda_0=0.2), **common)[1]["push_bonus"] == pytest.approx(0.2)
    with pytest.raises(ValueError, match="push_bonus"):
        config(push_bonus="always")


def test_unblocking_bonus_in_the_env_follows_the_scene():
    """In high pockets the heuristic's clearing push earns the bonus when it frees an axis, and only
    then; in a low scene, where the target is graspable already, no push earns it."""
    from prompted_explore.guidance.heuristic import heuristic_primitive

    goal = config(lambda_0=0.2, tau_cut=3, n_push=1, push_bonus="unblocking")
    env = PushFirstShaping(PushGraspEnv(config=FIRST_SETTING, motion={"blocked_grasp": "abort"}), goal)
    paid = freed = 0
    for i in range(8):
        _, info = env.reset(seed=1000 + i, options={"occlusion": "high"})
        assert not info["abstraction"]["target"]["free_grasp_yaws"]
        _, _, _, _, info = env.step(primitive_to_action(heuristic_primitive(info["abstraction"])))
        target = info["abstraction"]["target"]
        now_free = bool(target and target["free_grasp_yaws"])
        freed += now_free
        paid += info["shaping"]["push_bonus"] > 0
        assert (info["shaping"]["push_bonus"] > 0) == now_free
    assert freed >= 4 and paid == freed
    air_push = primitive_to_action(Primitive("push", {"x": 0.55, "y": -0.2, "direction": 3.0, "length": 0.02}))
    env.reset(seed=3, options={"occlusion": "low"})
    assert env.step(air_push)[4]["shaping"]["push_bonus"] == 0.0
    env.close()
