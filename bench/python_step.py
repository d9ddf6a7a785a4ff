#!/usr/bin/env python3
"""What soarsim.Simulation.step() adds to the engine's own step, from Python.

For each scenario, in interleaved rounds of the same run (seed): the engine alone
(Simulation.advance: every step in C++), step() with no actions (the same flight),
and step() with a bank command for UAV 0 at every step (wings level: another
flight, so its steps differ). Prints the median microseconds per step of each and
the medians of the per-round differences from the engine alone (what a step()
call adds).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_step.py [--rounds 7] [--json] [--max-added-us US]

With --max-added-us, exit status 1 if what step() adds (no actions, or the bank
command) is above US in any scenario (issue 16's target: 2 us; CI checks it).
"""

import argparse
import json
import os
import statistics
import sys
import time

import soarsim

HERE = os.path.dirname(os.path.abspath(__file__))


def per_step(sim, fly):
    sim.reset()
    start = time.perf_counter()
    fly(sim)
    return (time.perf_counter() - start) / sim.tick * 1e6


def engine(sim):
    sim.advance(1 << 62)


def no_actions(sim):
    step = sim.step
    while not step()[1]:
        pass


def bank_command(sim):
    step, action = sim.step, {0: {"bank_rad": 0.0}}
    while not step(action)[1]:
        pass


def measure(path, seed, rounds):
    sim = soarsim.Simulation(soarsim.Scenario.load(path), seed=seed)
    ways = {"engine": engine, "step": no_actions, "step_bank": bank_command}
    times = {k: [] for k in ways}
    steps = {}
    for _ in range(rounds):
        for k, fly in ways.items():
            times[k].append(per_step(sim, fly))
            steps[k] = sim.tick
    out = {k: statistics.median(v) for k, v in times.items()}
    out["added_us"] = statistics.median(s - e for s, e in zip(times["step"], times["engine"]))
    out["added_bank_us"] = statistics.median(s - e for s, e in zip(times["step_bank"], times["engine"]))
    out["steps"] = steps["step"]
    out["steps_bank"] = steps["step_bank"]
    out["uavs"] = sim.uav_count
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--rounds", type=int, default=7)
    p.add_argument("--json", action="store_true")
    p.add_argument("--max-added-us", type=float)
    a = p.parse_args()
    cases = [("paper_single_uav.yaml", 3), ("default.yaml", 1)]
    results = {name: measure(os.path.join(HERE, "..", "scenarios", name), seed, a.rounds) for name, seed in cases}
    if a.json:
        print(json.dumps(results, indent=1))
    else:
        table(results)
    if a.max_added_us is not None:
        over = [n for n, r in results.items() if max(r["added_us"], r["added_bank_us"]) > a.max_added_us]
        if over:
            print("python_step: step() adds more than %.2f us in %s" % (a.max_added_us, ", ".join(over)),
                  file=sys.stderr)
            return 1
        print("python_step: step() adds at most %.2f us in every scenario" % a.max_added_us, file=sys.stderr)
    return 0


def table(results):
    print("| scenario | UAVs | steps (bank) | engine (us/step) | step() | step(bank) | step() adds | step(bank) adds |")
    print("|---|---|---|---|---|---|---|---|")
    for name, r in results.items():
        print("| %s | %d | %d (%d) | %.2f | %.2f | %.2f | %.2f | %.2f |" % (
            name, r["uavs"], r["steps"], r["steps_bank"], r["engine"], r["step"], r["step_bank"], r["added_us"],
            r["added_bank_us"]))


if __name__ == "__main__":
    sys.exit(main())
