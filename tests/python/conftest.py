import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def pytest_addoption(parser):
    parser.addoption("--usvplan-cli", default=os.environ.get("USVPLAN_CLI", str(ROOT / "build" / "usvplan")),
                     help="path of the built usvplan program")


@pytest.fixture(scope="session")
def cli(request):
    path = request.config.getoption("--usvplan-cli")
    assert os.path.exists(path), f"usvplan CLI not found at {path}"
    return path


@pytest.fixture(scope="session")
def scenes():
    return ROOT / "scenarios"
