"""soarsim.resolve: a conflict case, as `soarsim resolve CASE.yaml --json`."""

import json
import math

import numpy as np
import pytest

import soarsim
from conftest import cli, source

CASE = source("scenarios", "rrt_cases", "case_000.yaml")


def test_a_head_on_case_is_solved_with_flyable_separated_trajectories():
    r = soarsim.resolve(CASE)
    assert r["solved"] and r["status"] == "solved"
    assert len(r["trajectories"]) == 2
    for t in r["trajectories"]:
        p = t["points"]
        assert list(p.dtype.names) == ["t_s", "x_m", "y_m", "z_m", "heading_rad"]
        assert np.all(np.diff(p["t_s"]) > 0)
        step = np.hypot(np.diff(p["x_m"]), np.diff(p["y_m"])) / np.diff(p["t_s"])
        assert np.all(abs(step - 13.89) < 0.5)  # at the airspeed
        assert t["path_length_m"] >= t["direct_length_m"] - 1e-6
    assert r["min_separation_m"] is None or r["min_separation_m"] >= 50.0


def test_it_gives_what_the_command_gives():
    r = soarsim.resolve(CASE, strategy="joint", seed=3)
    c = json.loads(cli("resolve", CASE, "--json", "--strategy", "joint", "--seed", "3").stdout)
    assert (r["status"], r["method"], r["iterations"]) == (c["status"], c["method"], c["iterations"])
    assert [t["path_length_m"] for t in r["trajectories"]] == c["path_length_m"]


def test_bad_options_and_cases_are_refused(tmp_path):
    with pytest.raises(ValueError, match="strategy"):
        soarsim.resolve(CASE, strategy="both")
    with pytest.raises(ValueError, match="algorithm"):
        soarsim.resolve(CASE, algorithm="astar")
    bad = tmp_path / "bad.yaml"
    bad.write_text("uavs:\n  - {id: 0, x_m: 1}\n")
    with pytest.raises(soarsim.ScenarioError) as e:
        soarsim.resolve(str(bad))
    assert e.value.file == str(bad)
