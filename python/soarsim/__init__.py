"""soarsim from Python: scenarios, runs, sweeps, wind maps, conflict
resolution, and a simulation stepped one engine step at a time.

    import soarsim
    result = soarsim.run(soarsim.Scenario.load("scenarios/paper_single_uav.yaml"), seed=3)
    print(result.summary["elapsed_s"], result.tracks[0]["z_m"].min())

Every array is a NumPy structured array whose fields are the run file's own
(soarsim.schema(), or `soarsim schema`): tracks[i] has t_s, x_m, y_m, z_m,
heading_rad, bank_rad, climb_rate_mps and mode; events["poi_visited"] the
fields of /events/poi_visited; and so on. Enum fields hold integers; their
names are in schema() (and RunResult.names).
"""

from ._core import (  # noqa: F401  (the public API)
    Scenario,
    ScenarioError,
    Simulation,
    __version__,
    digest,
    field_map,
    read_run,
    resolve,
    run,
    schema,
    sweep,
)

__all__ = [
    "RunResult", "Scenario", "ScenarioError", "Simulation", "digest", "field_map", "read_run",
    "resolve", "run", "schema", "sweep",
]


class RunResult:
    """A finished run, or a run file read back (the same shape either way).

    summary        dict: /summary's keys (enums by name), per_uav a list of dicts
    per_uav        structured array: /summary/per_uav
    tracks         list of structured arrays, one per UAV (index = UAV id)
    events         dict: event kind -> structured array (/events/<kind>)
    pois           structured array: every PoI at the end (/pois)
    thermals       structured array: every thermal that lived, at its birth
    thermal_track  structured array: true thermal centres at the log period
    meta           dict: /meta (seed, scenario_yaml, dt_s, ...)
    """

    __slots__ = ("summary", "per_uav", "tracks", "events", "pois", "thermals", "thermal_track", "meta")

    def __init__(self, parts):
        for name in self.__slots__:
            setattr(self, name, parts[name])

    def names(self, kind, field):
        """The names of an enum field's values: names("uavs", "mode") -> ["glide", ...]."""
        path = "/uavs/<id>" if kind == "uavs" else (
            kind if kind.startswith("/") else "/events/" + kind)
        for f in schema()[path]["fields"]:
            if f["name"] == field:
                return f["values"]
        raise KeyError(f"{path} has no field {field}")

    def __repr__(self):
        s = self.summary
        return (f"soarsim.RunResult({s['uavs']} UAVs, seed {s['seed']}, "
                f"{'complete' if s['mission_complete'] else 'not complete'} at {s['elapsed_s']:.1f} s)")
