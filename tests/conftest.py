import pytest

from prompted_explore.envs.env import PushGraspEnv


@pytest.fixture(scope="module")
def env():
    e = PushGraspEnv()
    yield e
    e.close()
