"""examples/thermal_policy.py runs and compares its policy with the built-in planner."""

import subprocess
import sys

from conftest import source


def test_the_example_flies_both_planners_over_its_seeds():
    out = subprocess.run([sys.executable, source("examples", "thermal_policy.py"), "--seeds", "2"],
                         capture_output=True, text=True, check=True).stdout
    lines = [l for l in out.splitlines() if l.startswith("| built-in") or l.startswith("| hand-written")]
    assert len(lines) == 2, out
    for l in lines:
        assert " of 2 |" in l
