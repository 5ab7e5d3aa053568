"""Shared by the tests of the Python module: the built proctex command and the source tree."""
import os
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="session")
def proctex_binary():
    return os.environ["PROCTEX_BINARY"]


@pytest.fixture(scope="session")
def source_dir():
    return os.environ["PROCTEX_SOURCE_DIR"]


@pytest.fixture
def run_command(proctex_binary, tmp_path):
    """Runs `proctex ARGS... -o OUT.npy` and returns the array it wrote."""
    def run(*args):
        out = tmp_path / "out.npy"
        subprocess.run([proctex_binary, *map(str, args), "-o", str(out)], check=True, capture_output=True)
        return np.load(out)
    return run
