"""Shared set-up of the Python module's tests: the paths CMake passes (python/test/CMakeLists.txt)."""
import os
import subprocess
from pathlib import Path

import pytest

import mpcbuilder as mb


def env_path(name: str) -> Path:
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set: run the tests through ctest (python/test/CMakeLists.txt)")
    return Path(value)


@pytest.fixture
def out_dir(request) -> Path:
    """A fresh directory per test under the build tree."""
    d = env_path("MPCB_TEST_OUT") / request.node.name
    subprocess.run(["rm", "-rf", str(d)], check=True)
    d.mkdir(parents=True)
    return d


@pytest.fixture
def lane_problem():
    """Ego on a straight road at 8 m/s, 1 m left of the lane centre, a parallel vehicle ahead."""
    problem = mb.compose(mb.kbm + mb.lk + mb.cs(v_ref=10.0) + mb.pv(0))
    x0 = problem.state({"ego.v": 8.0, "ego.y": 1.0, "pv/0.x": 25.0, "pv/0.y": 3.5, "pv/0.vx": 6.0})
    return problem, x0
