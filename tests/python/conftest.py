"""Shared fixtures of the Python module's tests: where the scenarios, the
test meshes and the rheo program are (CTest passes them in the environment)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def scenarios():
    """The repository's scenarios/ directory."""
    return pathlib.Path(os.environ.get("RHEO_SCENARIOS", ROOT / "scenarios"))


@pytest.fixture(scope="session")
def test_data():
    """tests/data (meshes)."""
    return pathlib.Path(os.environ.get("RHEO_TEST_DATA", ROOT / "tests" / "data"))


@pytest.fixture(scope="session")
def cli():
    """The rheo program of the same build."""
    path = os.environ.get("RHEO_CLI", str(ROOT / "build" / "release" / "apps" / "rheo" / "rheo"))
    assert os.access(path, os.X_OK), f"no rheo program at {path}"
    return path
