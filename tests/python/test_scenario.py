"""soarsim.Scenario: the same strict reader, and the same messages, as the files."""

import numpy as np
import pytest

import soarsim
from conftest import SMALL, source


def test_load_reads_a_scenario_file():
    import pathlib
    s = soarsim.Scenario.load(pathlib.Path(source("scenarios", "paper_single_uav.yaml")))
    assert s.file.endswith("paper_single_uav.yaml")
    assert s.uav_count == 1
    assert s.dt_s == 0.1
    assert "simulation" in s.text


def test_load_names_the_file_line_and_key_of_a_bad_value(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("simulation:\n  dt_s: 0.1\n  duration_limit_s: -5\n")
    with pytest.raises(soarsim.ScenarioError) as e:
        soarsim.Scenario.load(str(path))
    assert e.value.file == str(path)
    assert e.value.line == 3
    assert e.value.key == "simulation.duration_limit_s"
    assert str(e.value).startswith(f"{path}:3:")
    assert isinstance(e.value, ValueError)


def test_a_missing_file_is_a_scenario_error_naming_it(tmp_path):
    with pytest.raises(soarsim.ScenarioError, match="none.yaml"):
        soarsim.Scenario.load(str(tmp_path / "none.yaml"))


def test_from_dict_is_read_as_the_same_file_would_be():
    s = soarsim.Scenario.from_dict(SMALL, name="small")
    assert s.seed == 4 and s.uav_count == 2
    assert s.file == "small"
    r = s.resolved()
    assert r["uav_starts"].shape == (2,)
    assert list(r["uav_starts"].dtype.names) == ["x_m", "y_m", "z_m", "heading_rad"]
    assert r["pois"].shape == (5,)
    for axis in ("x_m", "y_m"):
        assert np.all((r["pois"][axis] >= 0) & (r["pois"][axis] <= 1500))


def test_from_dict_errors_name_the_line_of_its_text_and_the_key():
    d = {"simulation": {"seed": 1}, "uavs": {"count": 2, "z_m": 600, "colour": "red"}}
    with pytest.raises(soarsim.ScenarioError) as e:
        soarsim.Scenario.from_dict(d)
    assert e.value.key == "uavs.colour"
    assert e.value.file == "<dict>"
    text = "simulation:\n  seed: 1\nuavs:\n  count: 2\n  z_m: 600\n  colour: \"red\"\n"
    assert text.splitlines()[e.value.line - 1].strip().startswith("colour")


def test_from_dict_refuses_what_yaml_cannot_hold():
    with pytest.raises(TypeError, match="simulation.seed"):
        soarsim.Scenario.from_dict({"simulation": {"seed": object()}})
    with pytest.raises(soarsim.ScenarioError):
        soarsim.Scenario.from_dict({"simulation": {"dt_s": float("nan")}})


def test_numpy_values_and_lists_are_read():
    s = soarsim.Scenario.from_dict({
        "simulation": {"seed": np.int64(7)},
        "uavs": {"list": [{"x_m": 100.0, "y_m": 200.0, "z_m": 500}]},
        "pois": {"list": [{"x_m": 1500, "y_m": 1500}]},
    })
    assert s.seed == 7
    start = s.resolved()["uav_starts"][0]
    assert (start["x_m"], start["y_m"], start["z_m"]) == (100.0, 200.0, 500.0)


def test_settings_apply_over_the_file_and_are_checked():
    s = soarsim.Scenario.load(source("scenarios", "paper_table3.yaml"), settings={"thermals.radius_m": 150})
    assert s.settings == {"thermals.radius_m": "150"}
    t = s.with_settings({"uavs.z_m": 900.5})
    assert t.settings == {"thermals.radius_m": "150", "uavs.z_m": "900.5"}
    with pytest.raises(soarsim.ScenarioError) as e:
        s.with_settings({"thermals.no_such_key": 1})
    assert "thermals.no_such_key" in str(e.value)
    with pytest.raises(soarsim.ScenarioError):
        s.with_settings({"thermals.radius_m": -3})


def test_from_text_reads_yaml_text_and_names_it_in_errors():
    s = soarsim.Scenario.from_text("simulation: {seed: 9}\nuavs: {count: 2}\n", name="mine.yaml")
    assert s.seed == 9 and s.uav_count == 2 and s.file == "mine.yaml"
    with pytest.raises(soarsim.ScenarioError) as e:
        soarsim.Scenario.from_text("simulation: {seed: 9}\nuavs: {count: 0}\n", name="mine.yaml")
    assert (e.value.file, e.value.line, e.value.key) == ("mine.yaml", 2, "uavs.count")
