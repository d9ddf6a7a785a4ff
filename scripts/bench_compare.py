#!/usr/bin/python3
"""Runs two Google Benchmark executables interleaved and compares them with
Google Benchmark's own compare.py; with --gate, fails on a confirmed clear
regression. Called by scripts/bench-compare.sh, which says what it is for.

For each benchmark both executables share: --rounds rounds, each running the
base and the current executable once (the order alternating), each run giving
--repetitions repetitions. The repetitions are pooled per side into one JSON
file of Google Benchmark's format, with the median, mean and standard deviation
added as aggregates, so that compare.py reports the median's change and runs
its U test on all of them.
"""

import argparse
import json
import os
import re
import statistics
import subprocess
import sys

COMPARE_PY = "/usr/share/benchmark/compare.py"

# The gate's rule, in one place.
SLOWER_BY = 0.25  # median real time more than 25 % above the base's ...
P_BELOW = 0.01  # ... with the U test's p below this (real time)
ACCEPT = re.compile(r"^\s*Bench-regression:\s*(\S+)\s*:\s*(\S.*)$", re.IGNORECASE | re.MULTILINE)


def listed(exe, regex):
    out = subprocess.run([exe, "--benchmark_list_tests", "--benchmark_filter=" + regex],
                         check=True, capture_output=True, text=True).stdout
    return [line.strip() for line in out.splitlines() if line.strip()]


def run_one(exe, name, repetitions, min_time_s, path):
    """One process running one benchmark; its iteration runs (no aggregates)."""
    subprocess.run([exe, "--benchmark_filter=^" + re.escape(name) + "$",
                    "--benchmark_repetitions=%d" % repetitions, "--benchmark_min_time=%g" % min_time_s,
                    "--benchmark_out_format=json", "--benchmark_out=" + path,
                    "--benchmark_format=console"],
                   check=True, stdout=subprocess.DEVNULL)
    with open(path) as f:
        report = json.load(f)
    runs = [b for b in report["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    if any("error_occurred" in b for b in runs):
        raise RuntimeError("%s: %s failed: %s" % (exe, name, runs[0].get("error_message", "")))
    return report["context"], runs


def with_aggregates(runs, index):
    """The runs of one benchmark (the index-th compared), then their median, mean
    and stddev as aggregates; numbered so that compare.py keeps them together."""
    runs = [dict(r, family_index=index, per_family_instance_index=0, repetition_index=k)
            for k, r in enumerate(runs)]
    out = list(runs)
    for aggregate, f in (("mean", statistics.mean), ("median", statistics.median),
                         ("stddev", statistics.stdev if len(runs) > 1 else (lambda v: 0.0))):
        first = runs[0]
        out.append({
            "name": first["run_name"] + "_" + aggregate,
            "family_index": first.get("family_index", 0),
            "per_family_instance_index": first.get("per_family_instance_index", 0),
            "run_name": first["run_name"],
            "run_type": "aggregate",
            "repetitions": len(runs),
            "threads": first.get("threads", 1),
            "aggregate_name": aggregate,
            "aggregate_unit": "time",
            "iterations": len(runs),
            "real_time": f([r["real_time"] for r in runs]),
            "cpu_time": f([r["cpu_time"] for r in runs]),
            "time_unit": first["time_unit"],
        })
    return out


def interleaved(base_exe, current_exe, names, rounds, repetitions, min_time_s, work, tag):
    """{side: report} with every benchmark's pooled repetitions."""
    pooled = {"base": {}, "current": {}}
    context = {}
    exes = {"base": base_exe, "current": current_exe}
    for i, name in enumerate(names):
        for r in range(rounds):
            order = ("base", "current") if r % 2 == 0 else ("current", "base")
            for side in order:
                path = os.path.join(work, "%s-%s.json" % (tag, side))
                context[side], runs = run_one(exes[side], name, repetitions, min_time_s, path)
                pooled[side].setdefault(name, []).extend(runs)
                os.remove(path)
        print("  %d/%d %s" % (i + 1, len(names), name), file=sys.stderr, flush=True)
    reports = {}
    for side in pooled:
        benchmarks = []
        for index, name in enumerate(names):
            benchmarks.extend(with_aggregates(pooled[side][name], index))
        reports[side] = {"context": context[side], "benchmarks": benchmarks}
    return reports


def compare(reports, work, tag, out, labels):
    paths = {}
    for side, report in reports.items():
        paths[side] = os.path.join(work, "%s%s.json" % (side, tag))
        with open(paths[side] + ".tmp", "w") as f:
            json.dump(report, f, indent=1)
        os.replace(paths[side] + ".tmp", paths[side])
    print("compare.py: base %s (old) against %s (new); Time and CPU: (new - old) / old" % labels)
    subprocess.run(["/usr/bin/python3", COMPARE_PY, "-a", "--no-color", "--dump_to_json", out + ".tmp",
                    "benchmarks", paths["base"], paths["current"]], check=True)
    os.replace(out + ".tmp", out)
    with open(out) as f:
        return json.load(f)


def verdicts(diff):
    """{benchmark: (median change of real time, U test p of real time)}."""
    p = {d["name"]: d["utest"]["time_pvalue"] for d in diff if d.get("utest")}
    out = {}
    for d in diff:
        if d.get("run_type") == "aggregate" and d.get("aggregate_name") == "median":
            name = d["name"][: -len("_median")]
            out[name] = (d["measurements"][0]["time"], p.get(name))
    return out


def regressions(diff):
    return sorted(name for name, (change, p) in verdicts(diff).items()
                  if change > SLOWER_BY and p is not None and p < P_BELOW)


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--base", required=True)
    a.add_argument("--current", required=True)
    a.add_argument("--rounds", type=int, default=9)
    a.add_argument("--repetitions", type=int, default=1)
    a.add_argument("--filter", default=".")
    a.add_argument("--min-time", type=float, default=0.2, help="Google Benchmark's minimum time per repetition, s")
    a.add_argument("--work", required=True)
    a.add_argument("--out", required=True)
    a.add_argument("--base-name", default="base")
    a.add_argument("--current-name", default="current")
    a.add_argument("--gate", action="store_true")
    a.add_argument("--commit-messages")
    args = a.parse_args()

    current = listed(args.current, args.filter)
    base = set(listed(args.base, args.filter))
    names = [n for n in current if n in base]
    for n in current:
        if n not in base:
            print("bench-compare: %s is new (not in the base): not compared" % n, file=sys.stderr)
    for n in sorted(base - set(current)):
        print("bench-compare: %s is gone (only in the base)" % n, file=sys.stderr)
    if not names:
        print("bench-compare: no benchmark in common", file=sys.stderr)
        return 1
    labels = (args.base_name, args.current_name)
    diff = compare(interleaved(args.base, args.current, names, args.rounds, args.repetitions, args.min_time,
                               args.work, "run"),
                   args.work, "", args.out, labels)
    if not args.gate:
        return 0

    suspects = regressions(diff)
    rule = "median real time more than %d %% above the base's with p < %g" % (100 * SLOWER_BY, P_BELOW)
    if not suspects:
        print("bench-compare gate: passed (no benchmark with %s)" % rule)
        return 0
    print("bench-compare gate: %s; confirming with a second interleaved run: %s"
          % (rule, ", ".join(suspects)))
    second = compare(interleaved(args.base, args.current, suspects, args.rounds, args.repetitions, args.min_time,
                                 args.work, "confirm"), args.work, "-confirm", args.out.replace(".json", "") + "-confirm.json",
                     labels)
    confirmed = [n for n in regressions(second) if n in suspects]
    accepted = {}
    if args.commit_messages:
        with open(args.commit_messages) as f:
            for m in ACCEPT.finditer(f.read()):
                accepted[m.group(1)] = m.group(2).strip()
    first, again = verdicts(diff), verdicts(second)
    failed = []
    for n in confirmed:
        ratio1, ratio2 = 1 + first[n][0], 1 + again[n][0]
        if n in accepted:
            print("bench-compare gate: %s is %.2fx and %.2fx the base's time: accepted by its commit message (%s)"
                  % (n, ratio1, ratio2, accepted[n]))
        else:
            failed.append(n)
            print("bench-compare gate: REGRESSION %s: %.2fx the base's median time (p = %.2g), confirmed (%.2fx, p = %.2g)"
                  % (n, ratio1, first[n][1], ratio2, again[n][1]))
    for n in suspects:
        if n not in confirmed:
            print("bench-compare gate: %s not confirmed by the second run (%.2fx): noise" % (n, 1 + again[n][0]))
    if failed:
        print("bench-compare gate: failed. If a slowdown is intended, say so in the commit message, one line each:")
        for n in failed:
            print("    Bench-regression: %s: <why it is slower and why that is right>" % n)
        return 1
    print("bench-compare gate: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
