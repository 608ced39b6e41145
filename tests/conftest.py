import os
import tempfile

import pytest

from first_setting import FIRST_SETTING
from prompted_explore.core.cpu_share import JOBS_DIR_ENV
from prompted_explore.envs.env import PushGraspEnv

# The tests' runs note themselves as jobs in a folder of their own (core/cpu_share): a training run or benchmark
# elsewhere on the machine changes no thread count a test sees, and the tests' runs change none of theirs.
os.environ[JOBS_DIR_ENV] = tempfile.mkdtemp(prefix="prompted-explore-test-jobs-")


@pytest.fixture(scope="module")
def env():
    """The env of the geometry tests: the first setting (tests/first_setting.py)."""
    e = PushGraspEnv(config=FIRST_SETTING)
    yield e
    e.close()
