"""soarsim.sweep: as the command, grids included; bad input before any run."""

import csv
import os

import pytest

import soarsim
from conftest import cli, source, wall_clock_keys


def test_a_grid_sweep_runs_every_point_and_count_with_paired_seeds(small, tmp_path):
    out = str(tmp_path / "grid")
    rows = soarsim.sweep(small, out, runs=2, uavs=[1, 2], set={"thermals.radius_m": [80, 150]}, jobs=2)
    assert len(rows) == 2 * 2 * 2
    assert {r["settings"]["thermals.radius_m"] for r in rows} == {"80", "150"}
    # Run seeds depend on the run index only: grid points share random numbers.
    seeds = {(r["uavs"], r["run"], r["settings"]["thermals.radius_m"]): r["seed"] for r in rows}
    assert seeds[(1, 0, "80")] == seeds[(1, 0, "150")] == seeds[(2, 0, "80")]
    assert seeds[(1, 0, "80")] != seeds[(1, 1, "80")]
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        table = list(csv.DictReader(f))
    assert len(table) == len(rows)
    assert "thermals.radius_m" in table[0]
    for r in rows:
        assert os.path.isfile(os.path.join(out, r["file"]) if not os.path.isabs(r["file"]) else r["file"])
        assert r["summary"]["uavs"] == r["uavs"]


def test_the_same_sweep_as_the_command_gives_the_same_table(tmp_path):
    scenario = source("tests", "golden", "short_mission.yaml")
    soarsim.sweep(scenario, str(tmp_path / "py"), runs=2, jobs=1)
    assert cli("sweep", scenario, "--runs", "2", "--jobs", "1", "--out", str(tmp_path / "cli")).returncode == 0
    masked = lambda p: [l.split(",")[:-1] for l in open(p).read().splitlines()]  # the file column differs
    py, cl = masked(tmp_path / "py" / "summary.csv"), masked(tmp_path / "cli" / "summary.csv")
    header = py[0]
    wall = [i for i, k in enumerate(header) if k in wall_clock_keys()]
    strip = lambda rows: [[v for i, v in enumerate(row) if i not in wall] for row in rows]
    assert strip(py) == strip(cl)


def test_an_unknown_key_or_a_refused_value_fails_before_any_run(small, tmp_path):
    out = tmp_path / "bad"
    with pytest.raises(soarsim.ScenarioError, match="thermals.no_such"):
        soarsim.sweep(small, str(out), set={"thermals.no_such": [1, 2]})
    with pytest.raises(soarsim.ScenarioError, match="thermals.radius_m"):
        soarsim.sweep(small, str(out), set={"thermals.radius_m": [80, -1]})
    assert not out.exists() or not any(out.iterdir())
    with pytest.raises(TypeError):
        soarsim.sweep(small, str(out), set={"thermals.radius_m": 80})
