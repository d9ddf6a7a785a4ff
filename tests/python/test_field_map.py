"""soarsim.field_map: the true wind map, as `soarsim field` writes it."""

import numpy as np
import pytest

import soarsim


def test_the_map_has_its_lift_at_the_thermals_alive(small):
    m = soarsim.field_map(small, 120.0)
    assert m["w_mps"].shape == (len(m["y_m"]), len(m["x_m"]))
    assert m["t_s"] == 120.0 and m["z_m"] == 600.0
    th = m["thermals"]
    assert len(th) > 0
    for t in th:  # the cell nearest each centre lifts (its peak, less the sink of nothing: air only)
        i = int(np.argmin(abs(m["x_m"] - t["x_m"])))
        j = int(np.argmin(abs(m["y_m"] - t["y_m"])))
        if 0 < t["x_m"] < 1500 and 0 < t["y_m"] < 1500:
            assert m["w_mps"][j, i] > 0.5 * t["peak_mps"] - 1.0
    assert list(th.dtype.names) == [f["name"] for f in soarsim.schema()["/thermals/all"]["fields"]]


def test_another_altitude_and_seed_change_the_map(small):
    a = soarsim.field_map(small, 0.0)
    b = soarsim.field_map(small, 0.0, seed=99)
    assert not np.array_equal(a["w_mps"], b["w_mps"])
    high = soarsim.field_map(small, 0.0, altitude_m=5000.0)
    assert high["z_m"] == 5000.0


def test_a_bad_time_is_refused(small):
    with pytest.raises(ValueError):
        soarsim.field_map(small, -1.0)
    with pytest.raises(ValueError):
        soarsim.field_map(small, float("nan"))
