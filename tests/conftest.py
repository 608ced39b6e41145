import pytest

from first_setting import FIRST_SETTING
from prompted_explore.envs.env import PushGraspEnv


@pytest.fixture(scope="module")
def env():
    """The env of the geometry tests: the first setting (tests/first_setting.py)."""
    e = PushGraspEnv(config=FIRST_SETTING)
    yield e
    e.close()
