"""examples/first_run.py runs and prints FollowFace's weight."""
import os
import subprocess
import sys

from conftest import ROOT, pythonpath


def test_first_run_example():
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "first_run.py"), "--seconds", "3"], cwd=ROOT,
                       env=dict(os.environ, PYTHONPATH=pythonpath()), capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "behavior.FollowFace.weight" in r.stdout
    lines = [line for line in r.stdout.splitlines() if line.startswith("t=")]
    assert len(lines) >= 3
