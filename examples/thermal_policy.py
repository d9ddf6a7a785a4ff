#!/usr/bin/env python3
"""A hand-written policy flown with soarsim.Simulation, against the built-in planner.

The policy: fly to the nearest unvisited PoI; when below `--low` metres, turn
toward the strongest thermal the team believes in, climb in it to `--exit`
metres, then go on to the PoI. It trains nothing and knows nothing of the paper's
planner (no Point Assigner, no Thermal Manager slots, no deconfliction of its
own): it is what a first script looks like. Both fly the same scenario and seeds.

    PYTHONPATH=build/python /usr/bin/python3 examples/thermal_policy.py [--seeds 10]
"""

import argparse
import math
import os
import statistics
import sys

import numpy as np

import soarsim

HERE = os.path.dirname(os.path.abspath(__file__))


def plan_for(obs, uav, low_m, exit_m):
    """The waypoints the policy wants UAV uav to fly now, or None for no PoI left."""
    left = ~obs["poi_visited"]
    if not left.any():
        return None
    x, y, z = obs["x_m"][uav], obs["y_m"][uav], obs["z_m"][uav]
    d = np.hypot(obs["poi_x_m"][left] - x, obs["poi_y_m"][left] - y)
    k = int(np.argmin(d))
    poi = (float(obs["poi_x_m"][left][k]), float(obs["poi_y_m"][left][k]))
    thermals = obs["thermals"][obs["thermals"]["usable"].astype(bool)]
    if z >= low_m or len(thermals) == 0:
        return [poi]
    best = thermals[int(np.argmax(thermals["strength_mps"]))]
    at = {"x_m": float(best["x_m"]), "y_m": float(best["y_m"]), "thermal": int(best["id"]),
          "drift_x_mps": float(best["drift_x_mps"]), "drift_y_mps": float(best["drift_y_mps"])}
    return [dict(at, kind="thermal_entry"), dict(at, kind="thermal_exit", z_m=exit_m), poi]


def fly_policy(scenario, seed, low_m, exit_m, period_s=5.0):
    sim = soarsim.Simulation(scenario, seed=seed)
    obs = sim.reset()
    every = max(1, round(period_s / scenario.dt_s))
    targets = [None] * sim.uav_count
    done = False
    while not done:
        actions = None
        if sim.tick % every == 0:
            actions = {}
            for uav in range(sim.uav_count):
                if obs["failed"][uav] or obs["mode"][uav] == 1:  # out, or climbing: let it climb
                    continue
                plan = plan_for(obs, uav, low_m, exit_m)
                key = None if plan is None else repr([w if isinstance(w, tuple) else w["kind"] for w in plan])
                if plan is not None and key != targets[uav]:
                    actions[uav] = {"waypoints": plan}
                    targets[uav] = key
        obs, done, info = sim.step(actions or None)
    return sim.result().summary


def row(name, summaries):
    complete = [s for s in summaries if s["mission_complete"]]
    times = [s["elapsed_s"] for s in complete]
    return "| %s | %d of %d | %s | %.1f | %.0f | %d |" % (
        name, len(complete), len(summaries),
        "%.0f" % statistics.median(times) if times else "-",
        statistics.mean(s["pois_visited"] for s in summaries),
        min(s["min_altitude_m"] for s in summaries),
        sum(s["thermal_climbs"] for s in summaries))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=os.path.join(HERE, "..", "scenarios", "paper_single_uav.yaml"))
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--low", type=float, default=700.0, help="climb when below this (m)")
    p.add_argument("--exit", type=float, default=1100.0, help="climb to this (m)")
    a = p.parse_args()
    scenario = soarsim.Scenario.load(a.scenario)
    seeds = range(1, a.seeds + 1)
    policy = [fly_policy(scenario, s, a.low, a.exit) for s in seeds]
    builtin = [soarsim.run(scenario, seed=s).summary for s in seeds]
    print("%s, seeds 1 to %d:\n" % (os.path.basename(a.scenario), a.seeds))
    print("| planner | complete | median time (s) | PoIs visited | lowest (m) | climbs |")
    print("|---|---|---|---|---|---|")
    print(row("built-in (BRHS, Thermal Manager)", builtin))
    print(row("hand-written: nearest PoI, climb when low", policy))
    return 0


if __name__ == "__main__":
    sys.exit(main())
