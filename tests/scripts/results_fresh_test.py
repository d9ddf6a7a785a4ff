#!/usr/bin/python3
"""results/ freshness (scripts/results_fresh.py): byte for byte, but for the
fields the one wall-clock rule names; stale, missing and unexpected files named."""

import io
import json
import os
import shutil
import sys
import tempfile
import unittest
from contextlib import redirect_stdout

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import results_fresh  # noqa: E402

SCHEMA = [{"path": "/summary", "fields": [{"name": "elapsed_s", "wall_clock": False},
                                          {"name": "wall_s", "wall_clock": True}]}]
BENCH = """Made by scripts/bench-rrt-results.sh (run by scripts/reproduce.sh) on 2026-12-15 at commit
4278e27; machine: AMD EPYC, 2 cores;

| planner | cases | success | mean_s | median_s |
|---|---|---|---|---|
| ours | 180 | 1.00 | 0.0065 | 0.0031 |
"""
LOG = """OMPL version 1.5.2
Running on vm
Starting at 2026-12-15 07:17:38 UTC
<<<|
soarsim bench-rrt --jobs 2
|>>>
<<<|
AMD EPYC, 2 cores
|>>>
57.3 seconds spent to collect the data
2 properties for each run
solved BOOLEAN
time REAL
1 runs
1; 0.0030770799999999998; 
.
"""


class Fresh(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()
        self.kept, self.made = os.path.join(self.dir, "kept"), os.path.join(self.dir, "made")
        os.makedirs(os.path.join(self.kept, "runs"))  # never compared
        self.write(self.kept, "table2.md", "| a |\n|---|\n| 1 |\n")
        self.write(self.kept, "table3_runs.csv", "run,elapsed_s,wall_s\n0,1315.2,0.028\n")
        self.write(self.kept, "bench_rrt.md", BENCH)
        self.write(self.kept, "bench_rrt_head-on.log", LOG)
        self.write(self.kept, "fig.png", b"\x89PNG\0\1")
        shutil.copytree(self.kept, self.made)
        self.write(self.made, "runs/big.h5", "not a result")

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, folder, name, content):
        mode = "wb" if isinstance(content, bytes) else "w"
        with open(os.path.join(folder, name), mode) as f:
            f.write(content)

    def check(self):
        schema = os.path.join(self.dir, "schema.json")
        with open(schema, "w") as f:
            json.dump(SCHEMA, f)
        out = io.StringIO()
        with redirect_stdout(out):
            status = results_fresh.main(["results_fresh.py", self.kept, self.made, schema])
        return status, out.getvalue()

    def test_the_same_files_are_fresh(self):
        self.assertEqual(self.check()[0], 0)

    def test_wall_clock_fields_may_differ(self):
        self.write(self.made, "table3_runs.csv", "run,elapsed_s,wall_s\n0,1315.2,0.051\n")
        self.write(self.made, "bench_rrt.md", BENCH.replace("2026-12-15", "2026-12-16").replace("0.0065", "0.0071")
                   .replace("4278e27; machine: AMD EPYC", "1d8b927; machine: Intel Xeon"))
        self.write(self.made, "bench_rrt_head-on.log", LOG.replace("0.0030770799999999998", "0.0041")
                   .replace("57.3", "61.0").replace("AMD EPYC", "Intel Xeon"))
        self.assertEqual(self.check(), (0, self.check()[1]))

    def test_a_deterministic_field_may_not(self):
        self.write(self.made, "table3_runs.csv", "run,elapsed_s,wall_s\n0,1315.3,0.028\n")
        self.write(self.made, "bench_rrt.md", BENCH.replace("| 1.00 |", "| 0.99 |"))
        self.write(self.made, "bench_rrt_head-on.log", LOG.replace("--jobs 2", "--jobs 3"))
        status, out = self.check()
        self.assertEqual(status, 1)
        for name in ("table3_runs.csv", "bench_rrt.md", "bench_rrt_head-on.log"):
            self.assertIn("stale: results/%s: differs" % name, out)

    def test_a_figure_is_compared_byte_for_byte(self):
        self.write(self.made, "fig.png", b"\x89PNG\0\2")
        status, out = self.check()
        self.assertEqual(status, 1)
        self.assertIn("stale: results/fig.png: differs from what scripts/reproduce.sh makes now\n", out)

    def test_a_file_not_remade_or_not_checked_in_is_named(self):
        os.remove(os.path.join(self.made, "table2.md"))
        self.write(self.made, "new.md", "x")
        status, out = self.check()
        self.assertEqual(status, 1)
        self.assertIn("results/table2.md: not made by scripts/reproduce.sh", out)
        self.assertIn("results/new.md: made by scripts/reproduce.sh but not checked in", out)


if __name__ == "__main__":
    unittest.main()
