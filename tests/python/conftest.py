"""What every test of the module shares: paths, and small scenarios."""

import os
import subprocess

import pytest

SOURCE = os.environ.get("SOARSIM_SOURCE_DIR", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
EXE = os.environ.get("SOARSIM_EXE", os.path.join(SOURCE, "build", "soarsim"))

# A short mission with thermals and two UAVs: most event kinds get rows.
SMALL = {
    "simulation": {"seed": 4, "duration_limit_s": 600},
    "environment": {"width_m": 1500, "height_m": 1500},
    "uavs": {"count": 2, "z_m": 600},
    "pois": {"count": 5},
}


def source(*parts):
    return os.path.join(SOURCE, *parts)


def cli(*args):
    """Runs the soarsim executable; returns the CompletedProcess."""
    return subprocess.run([EXE, *args], capture_output=True, text=True)


@pytest.fixture
def small():
    import soarsim
    return soarsim.Scenario.from_dict(SMALL, name="small")


def deterministic(path, table):
    """table (a structured array of the schema object at path) without its wall-clock fields."""
    import soarsim
    keep = [f["name"] for f in soarsim.schema()[path]["fields"] if not f["wall_clock"]]
    return b"".join(table[name].tobytes() for name in keep)


def wall_clock_keys(path="/summary"):
    import soarsim
    return {f["name"] for f in soarsim.schema()[path]["fields"] if f["wall_clock"]}
