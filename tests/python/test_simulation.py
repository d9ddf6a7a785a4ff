"""soarsim.Simulation: the engine stepped from Python, deterministic, with
commands and waypoints from outside."""

import hashlib
import math

import numpy as np
import pytest

import soarsim
from conftest import SMALL, source

ONE_UAV = {
    "simulation": {"seed": 3, "duration_limit_s": 300},
    "thermals": {"still_air": True},
    "uavs": {"list": [{"x_m": 1000, "y_m": 1000, "z_m": 900, "heading_rad": 0}]},
    "pois": {"list": [{"x_m": 1800, "y_m": 1000}]},
}


def one_uav():
    return soarsim.Scenario.from_dict(ONE_UAV)


def obs_hash(obs):
    h = hashlib.sha256()
    for k in sorted(obs):
        h.update(k.encode())
        h.update(np.ascontiguousarray(obs[k]).tobytes())
    return h.hexdigest()


def test_reset_gives_the_observation_its_space_describes(small):
    sim = soarsim.Simulation(small)
    obs = sim.reset()
    space = sim.observation_space
    assert set(obs) == set(space)
    for k, v in obs.items():
        if space[k]["shape"] != (-1,):
            assert v.shape == tuple(space[k]["shape"]), k
    assert obs["x_m"].shape == (2,) and obs["poi_visited"].shape == (5,)
    assert float(obs["t_s"]) == 0.0
    assert space["mode"]["values"] == ["glide", "climb", "hold", "failed"]
    assert set(sim.action_space) == {"bank_rad", "climb", "waypoints"}
    assert sim.action_space["bank_rad"]["high"] == pytest.approx(math.radians(30))


def test_stepping_without_actions_is_the_run(small, tmp_path):
    sim = soarsim.Simulation(small)
    done, n = False, 0
    while not done:
        obs, done, info = sim.step()
        n += 1
    assert n == sim.tick
    sim.write(str(tmp_path / "stepped.h5"))
    soarsim.run(small, out=str(tmp_path / "run.h5"))
    assert soarsim.digest(str(tmp_path / "stepped.h5")) == soarsim.digest(str(tmp_path / "run.h5"))
    assert info["pois_visited"] == sim.result().summary["pois_visited"]
    with pytest.raises(ValueError, match="ended"):
        sim.step()


def test_the_same_seed_and_actions_give_the_same_bytes(tmp_path):
    def fly(path):
        sim = soarsim.Simulation(soarsim.Scenario.from_dict(SMALL), seed=8)
        hashes = []
        while not sim.done:
            k = sim.tick
            actions = {1: {"bank_rad": 0.2}} if k % 40 < 15 else None
            if k == 200:
                actions = {0: {"waypoints": [(700.0, 700.0), {"kind": "hold", "x_m": 700, "y_m": 700}]}}
            obs, done, info = sim.step(actions)
            hashes.append(obs_hash(obs))
        sim.write(str(path))
        return hashes
    a, b = fly(tmp_path / "a.h5"), fly(tmp_path / "b.h5")
    assert a == b
    assert soarsim.digest(str(tmp_path / "a.h5")) == soarsim.digest(str(tmp_path / "b.h5"))


def test_a_bank_command_is_flown_for_one_step_at_most_at_the_limit():
    sim = soarsim.Simulation(one_uav())
    obs = sim.reset()
    before = float(obs["heading_rad"][0])
    obs, _, _ = sim.step({0: {"bank_rad": 2.0}})
    assert obs["bank_rad"][0] == pytest.approx(math.radians(30))
    rate = 9.80665 * math.tan(math.radians(30)) / 13.89
    assert float(obs["heading_rad"][0]) - before == pytest.approx(rate * 0.1, rel=1e-6)
    obs, _, _ = sim.step([{"bank_rad": -0.1}])
    assert obs["bank_rad"][0] == pytest.approx(-0.1)


def test_waypoints_are_flown_from_then_on_and_the_uavs_planner_leaves_it():
    sim = soarsim.Simulation(one_uav())
    sim.reset()
    obs, _, _ = sim.step({0: {"waypoints": [(300.0, 1000.0)]}})
    assert obs["external"][0]
    for _ in range(600):
        obs, done, _ = sim.step()
    assert obs["x_m"][0] < 400.0  # turned round and flew 60 s west, away from the PoI
    assert not obs["poi_visited"][0]


def test_the_observation_is_refreshed_in_place_and_read_only():
    sim = soarsim.Simulation(one_uav())
    obs = sim.reset()
    x = obs["x_m"]
    obs2, _, _ = sim.step()
    assert obs2["x_m"] is x and x[0] > 1000.0
    with pytest.raises(ValueError):
        x[0] = 0.0


def test_the_sensed_altitude_is_the_altimeters():
    sim = soarsim.Simulation(one_uav())
    obs = sim.reset()
    z = [float(obs["z_m"][0])]
    for _ in range(3):
        obs, _, _ = sim.step()
        z.append(float(obs["z_m"][0]))
    # Read at the start of the last step (the state then), its rate from the one before.
    assert float(obs["sensed_altitude_m"][0]) == z[2]
    assert float(obs["sensed_climb_rate_mps"][0]) == pytest.approx((z[2] - z[1]) / 0.1)
    noisy = soarsim.Scenario.from_dict(ONE_UAV, settings={"sensors.barometer.enabled": True})
    sim = soarsim.Simulation(noisy)
    for _ in range(50):
        obs, _, _ = sim.step()
    assert float(obs["sensed_altitude_m"][0]) == round(float(obs["sensed_altitude_m"][0]))  # whole metres


def test_believed_thermals_appear_as_they_are_detected():
    sim = soarsim.Simulation(soarsim.Scenario.load(source("scenarios", "paper_single_uav.yaml")), seed=3)
    sim.reset()
    while len(sim.observation["thermals"]) == 0:
        sim.advance(10)
    th = sim.observation["thermals"]
    names = [f["name"] for f in sim.observation_space["thermals"]["fields"]]
    assert list(th.dtype.names) == names
    assert th["strength_mps"][0] > 0 and th["radius_m"][0] > 0


def test_reset_repeats_the_run_or_starts_another_seed(small):
    sim = soarsim.Simulation(small)
    first = sim.reset()["x_m"].copy()
    sim.advance(100)
    assert np.array_equal(sim.reset()["x_m"], first)
    assert not np.array_equal(sim.reset(seed=77)["x_m"], first)


def test_bad_actions_are_refused_with_what_is_wrong():
    sim = soarsim.Simulation(one_uav())
    sim.reset()
    with pytest.raises(ValueError, match="unknown action key"):
        sim.step({0: {"pitch": 1}})
    with pytest.raises(IndexError):
        sim.step({4: {"bank_rad": 0.1}})
    with pytest.raises(ValueError, match="2 actions for 1 UAVs"):
        sim.step([None, None])
    with pytest.raises(ValueError, match="climb goes with bank_rad"):
        sim.step({0: {"climb": True}})
    with pytest.raises(ValueError, match="not finite"):
        sim.step({0: {"bank_rad": float("nan")}})
    with pytest.raises(ValueError, match="waypoint kind"):
        sim.step({0: {"waypoints": [{"kind": "loop", "x_m": 1, "y_m": 2}]}})
    with pytest.raises(ValueError, match="exit must follow an entry"):
        sim.step({0: {"waypoints": [{"kind": "thermal_exit", "x_m": 1, "y_m": 2, "z_m": 900}]}})
    with pytest.raises(TypeError):
        sim.step("left")
    assert sim.tick == 0  # nothing was stepped
