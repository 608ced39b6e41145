"""``motion.blocked_grasp``: what a grasp does when its guarded descent lands on a neighbour.

With ``close`` (the first setting) the jaw closes where it stopped and drags the blocks under it, so
repeated centred grasps clear a pocket without any push; with ``abort`` the open jaw lifts and the
scene stays as it was, so a high pocket needs the clearing push the geometry says it needs. The
physical checks of tests/test_physics.py hold in both (seeded counts).
"""

import numpy as np
import pytest

from first_setting import first_setting
from prompted_explore.envs.env import PushGraspEnv
from prompted_explore.envs.primitive_schema import GRASP
from prompted_explore.evaluation.policies import heuristic_policy

N = 12


def _env(mode: str) -> PushGraspEnv:
    return PushGraspEnv(config=first_setting(action={"frame": "target"}, motion={"blocked_grasp": mode}))


@pytest.fixture(scope="module")
def envs():
    made = {mode: _env(mode) for mode in ("close", "abort")}
    yield made
    for e in made.values():
        e.close()


def _centred_grasp() -> np.ndarray:
    a = np.zeros(9, dtype=np.float32)
    a[0], a[3] = 1.0, GRASP.spec("z").to_normalized(0.025)
    return a


def _repeated_grasps(env: PushGraspEnv, seed: int, level: str, tries: int = 5) -> tuple[bool, int, list[dict]]:
    """Up to ``tries`` centred grasps; (success, blocks moved in all, outcomes)."""
    env.reset(seed=seed, options={"occlusion": level})
    moved, outcomes = 0, []
    for _ in range(tries):
        _, _, term, _, info = env.step(_centred_grasp())
        outcomes.append(info["outcome"])
        moved += len(info["outcome"]["blocks_moved"])
        if term:
            return bool(info["success"]), moved, outcomes
    return False, moved, outcomes


def test_an_aborted_grasp_leaves_the_pocket_as_it_was(envs):
    aborted = 0
    for i in range(N):
        _, moved, outcomes = _repeated_grasps(envs["abort"], 4000 + i, "high")
        assert moved == 0
        for out in outcomes:
            assert out["held"] is False
            assert out["grasp_aborted"] == out["descent_blocked"]
            aborted += out["grasp_aborted"]
    assert aborted >= 0.9 * 5 * N  # in a high pocket the open jaw lands on a neighbour


def test_repeated_grasps_clear_a_high_pocket_only_when_blocked_grasps_close(envs):
    wins = {mode: sum(_repeated_grasps(env, 4000 + i, "high")[0] for i in range(N)) for mode, env in envs.items()}
    assert wins["abort"] == 0
    assert wins["close"] >= N // 3  # the first setting's loophole, measured: 12 of 20 at seeds 7000+


@pytest.mark.parametrize("mode", ["close", "abort"])
def test_physical_checks_hold_in_both_modes(envs, mode):
    env = envs[mode]
    low = sum(_repeated_grasps(env, 3000 + i, "low", tries=1)[0] for i in range(N))
    direct = sum(_repeated_grasps(env, 1000 + i, "high", tries=1)[0] for i in range(N))
    policy, pushed = heuristic_policy(env.encode_primitive), 0
    for i in range(20):  # test_physics.py's seeds and threshold
        obs, info = env.reset(seed=2000 + i, options={"occlusion": "high"})
        for _ in range(3):
            obs, _, term, trunc, info = env.step(policy(obs, info))
            if term or trunc:
                break
        pushed += info["success"]
    assert low >= 0.9 * N  # an offset-0 grasp in a low scene holds
    assert direct <= 0.1 * N  # a direct grasp in a high pocket fails
    assert pushed >= 0.6 * 20  # push, then grasp: the pocket opens


def test_an_unknown_blocked_grasp_mode_is_refused():
    with pytest.raises(ValueError, match="blocked_grasp"):
        _env("retry")
