"""Shared fixtures of the Python package's tests: the project root, the `mexi` binary, and the
package on sys.path when pytest is run by hand (PYTHONPATH=build/python:python is ctest's)."""
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("MEXI_BUILD_DIR", ROOT / "build"))
for p in (BUILD / "python", ROOT / "python"):
    if str(p) not in sys.path:
        sys.path.append(str(p))



def pythonpath():
    """PYTHONPATH for a child Python that imports mexi as this one does."""
    return os.pathsep.join([str(BUILD / "python"), str(ROOT / "python"), os.environ.get("PYTHONPATH", "")])


# the shortest shipped scenario (10 s, 250 ticks): what the same-twin tests compare
SHORT_SCENARIO = "scenarios/loud_noise.yaml"


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def mexi_binary():
    path = pathlib.Path(os.environ.get("MEXI_BINARY", BUILD / "mexi"))
    if not path.exists():
        pytest.fail(f"no mexi binary at {path} (build it, or set MEXI_BINARY)")
    return path


@pytest.fixture(scope="session")
def cli_run(mexi_binary, tmp_path_factory):
    """The short scenario run by the binary, as a user runs it: its output folder."""
    out = tmp_path_factory.mktemp("cli") / "loud_noise"
    subprocess.run([str(mexi_binary), "run", SHORT_SCENARIO, "--out", str(out), "--quiet"], cwd=ROOT, check=True,
                   stdout=subprocess.DEVNULL)
    return out
