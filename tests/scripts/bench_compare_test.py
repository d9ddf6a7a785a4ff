#!/usr/bin/python3
"""The benchmark gate's rule (scripts/bench_compare.py) on compare.py reports
made by hand: what fails, what a second run clears, what a commit line accepts."""

import os
import re
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import bench_compare  # noqa: E402


def report(name, change, p):
    """compare.py's --dump_to_json entries for one benchmark: its U test and its median."""
    return [
        {"name": name, "run_type": "iteration", "utest": {"time_pvalue": p, "cpu_pvalue": p}, "measurements": []},
        {"name": name + "_median", "run_type": "aggregate", "aggregate_name": "median",
         "measurements": [{"time": change, "cpu": change}], "utest": {}},
    ]


class Gate(unittest.TestCase):
    def test_slower_by_more_than_a_quarter_with_a_small_p_fails(self):
        diff = report("BM_EngineSteps/1", 1.0, 0.0004) + report("BM_Field", 0.10, 0.0004)
        self.assertEqual(bench_compare.regressions(diff), ["BM_EngineSteps/1"])

    def test_a_large_change_without_significance_passes(self):
        self.assertEqual(bench_compare.regressions(report("BM_Noisy", 0.8, 0.05)), [])

    def test_just_under_the_threshold_passes(self):
        self.assertEqual(bench_compare.regressions(report("BM_A", 0.25, 0.0001)), [])

    def test_faster_never_fails(self):
        self.assertEqual(bench_compare.regressions(report("BM_A", -0.6, 0.0001)), [])

    def test_no_u_test_never_fails(self):
        diff = report("BM_A", 1.0, 0.0)
        diff[0]["utest"] = {}
        self.assertEqual(bench_compare.regressions(diff), [])

    def test_a_commit_line_names_the_benchmark_and_the_reason(self):
        text = "Exact arcs\n\nBench-regression: BM_EngineSteps/50: exact arcs cost a third more\nother text\n"
        found = {m.group(1): m.group(2) for m in bench_compare.ACCEPT.finditer(text)}
        self.assertEqual(found, {"BM_EngineSteps/50": "exact arcs cost a third more"})
        self.assertFalse(list(bench_compare.ACCEPT.finditer("Bench-regression: BM_A:\n")))  # no reason


class Aggregates(unittest.TestCase):
    def test_pooled_runs_get_their_median_and_stay_together(self):
        runs = [{"run_name": "BM_A", "real_time": t, "cpu_time": t, "time_unit": "ns"} for t in (3.0, 1.0, 2.0)]
        out = bench_compare.with_aggregates(runs, 4)
        median = [b for b in out if b.get("aggregate_name") == "median"][0]
        self.assertEqual(median["real_time"], 2.0)
        self.assertEqual({b["family_index"] for b in out}, {4})
        self.assertEqual([b["repetition_index"] for b in out[:3]], [0, 1, 2])


if __name__ == "__main__":
    unittest.main()
