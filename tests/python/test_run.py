"""soarsim.run and soarsim.read_run: one result type, the run file's own fields."""

import numpy as np
import pytest

import soarsim
from conftest import cli, deterministic, source


def fields(path):
    return [f["name"] for f in soarsim.schema()[path]["fields"]]


def test_a_run_has_its_summary_tracks_and_events_by_the_schema(small):
    r = soarsim.run(small)
    assert r.summary["uavs"] == 2 and r.summary["seed"] == 4
    assert len(r.tracks) == 2
    assert list(r.tracks[0].dtype.names) == fields("/uavs/<id>")
    assert r.tracks[0]["t_s"][0] == 0.0
    assert np.all(np.diff(r.tracks[0]["t_s"]) > 0)
    for kind, table in r.events.items():
        assert list(table.dtype.names) == fields("/events/" + kind), kind
    assert len(r.events["thermal_detected"]) > 0
    assert list(r.pois.dtype.names) == fields("/pois")
    assert len(r.pois) == 5
    assert r.names("uavs", "mode") == ["glide", "climb", "hold", "failed"]
    assert len(r.per_uav) == 2 and len(r.summary["per_uav"]) == 2


def test_seed_and_uavs_override_the_scenario(small):
    r = soarsim.run(small, seed=11, uavs=3)
    assert r.summary["seed"] == 11 and r.summary["uavs"] == 3 and len(r.tracks) == 3


def test_a_path_is_a_scenario_too():
    r = soarsim.run(source("tests", "golden", "short_mission.yaml"))
    assert r.summary["mission_complete"]


def test_the_same_seed_gives_the_same_run(small):
    a, b = soarsim.run(small), soarsim.run(small)
    for ta, tb in zip(a.tracks, b.tracks):
        assert ta.tobytes() == tb.tobytes()
    for kind in a.events:  # wall-clock columns (rrt_resolution's wall_us) aside
        path = "/events/" + kind
        assert deterministic(path, a.events[kind]) == deterministic(path, b.events[kind]), kind


def test_out_writes_the_file_the_command_writes(tmp_path):
    scenario = source("tests", "golden", "short_mission.yaml")
    soarsim.run(scenario, out=str(tmp_path / "py.h5"))
    assert cli("run", scenario, "--out", str(tmp_path / "cli.h5")).returncode == 0
    assert soarsim.digest(str(tmp_path / "py.h5")) == soarsim.digest(str(tmp_path / "cli.h5"))
    assert cli("digest", str(tmp_path / "py.h5")).stdout == soarsim.digest(str(tmp_path / "cli.h5"))


def test_read_run_gives_what_the_run_gave(small, tmp_path):
    r = soarsim.run(small, out=str(tmp_path / "run.h5"))
    f = soarsim.read_run(str(tmp_path / "run.h5"))
    for ta, tb in zip(r.tracks, f.tracks):
        assert ta.tobytes() == tb.tobytes()
    for kind in r.events:
        assert r.events[kind].tobytes() == f.events[kind].tobytes(), kind
    for name in ("pois", "thermals", "thermal_track", "per_uav"):
        assert getattr(r, name).tobytes() == getattr(f, name).tobytes(), name
    same = lambda a, b: a == b or (a != a and b != b)  # NaN is NaN
    assert all(same(r.summary[k], f.summary[k]) for k in r.summary if k != "per_uav")
    assert f.meta["seed"] == 4 and f.meta["scenario_yaml"] == small.text


def test_read_run_refuses_what_is_not_a_run_file(small, tmp_path):
    with pytest.raises(OSError, match="none.h5: no such file"):
        soarsim.read_run(str(tmp_path / "none.h5"))
    (tmp_path / "text.h5").write_text("no")
    with pytest.raises(OSError, match="not an HDF5 file"):
        soarsim.read_run(str(tmp_path / "text.h5"))
    assert cli("field", source("tests", "golden", "short_mission.yaml"), "--time", "0",
               "--out", str(tmp_path / "field.h5")).returncode == 0
    with pytest.raises(OSError, match="field.h5: /summary"):
        soarsim.read_run(str(tmp_path / "field.h5"))


def test_a_bad_scenario_argument_is_a_type_error():
    with pytest.raises(TypeError):
        soarsim.run(42)


def test_a_results_arrays_are_made_once_and_own_their_data(small):
    r = soarsim.run(small)
    assert r.tracks[0] is r.tracks[0] and r.events["poi_visited"] is r.events["poi_visited"]
    for a in [*r.tracks, *r.events.values(), r.pois, r.thermals, r.thermal_track, r.per_uav]:
        assert a.base is None and a.flags.owndata  # filled from the records, not a view of another copy


def test_paths_may_be_pathlib_paths_and_a_missing_folder_fails_before_the_run(small, tmp_path):
    r = soarsim.run(small, out=tmp_path / "run.h5")
    assert soarsim.read_run(tmp_path / "run.h5").summary["seed"] == r.summary["seed"]
    with pytest.raises(FileNotFoundError, match="no folder"):
        soarsim.run(small, out=tmp_path / "none" / "run.h5")


def test_help_explains_run():
    doc = soarsim.run.__doc__
    for word in ("Parameters", "seed", "uavs", "out", "Returns", "RunResult", "Raises"):
        assert word in doc
