import os
import pathlib
import sys

import pytest

HERE = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
REPO = HERE.parent.parent


@pytest.fixture(scope="session")
def cli():
    """The slungsim CLI of the same build (set by ctest), for comparisons with the CLI's files."""
    path = os.environ.get("SLUNGSIM_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("SLUNGSIM_CLI is not set (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def repo():
    return REPO
