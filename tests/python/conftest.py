"""Shared fixtures of the Python module's tests: the telos CLI, the source tree, a scratch folder.

ctest runs these with PYTHONPATH at the build's python/ folder, TELOS_CLI at the telos binary and
TELOS_SOURCE_DIR at the source tree (tests/python/CMakeLists.txt).
"""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ["TELOS_SOURCE_DIR"])
CLI = os.environ["TELOS_CLI"]
SCENARIO = SOURCE / "scenarios" / "paper" / "task1-joystick.yaml"


def run_cli(*args, check=True):
    """Runs the telos CLI; returns the finished process (stdout and stderr as text)."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True, timeout=120)
    if check and done.returncode != 0:
        raise AssertionError(f"telos {' '.join(map(str, args))} failed: {done.stderr}")
    return done


@pytest.fixture
def work(tmp_path):
    return tmp_path
