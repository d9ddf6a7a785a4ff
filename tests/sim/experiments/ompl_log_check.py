"""CTest OmplLog.ReadsAsOmplBenchmarkStatisticsDoes: soarsim bench-rrt --ompl-log
on one case of every class writes one log per class that our reader of OMPL's
grammar (ompl_log_reader.py) reads, each into Planner Arena's tables (an
in-memory SQLite database, as ompl_benchmark_statistics.py makes them); a bad
case writes nothing and exits 2.

    python3 ompl_log_check.py SOARSIM_EXE SOURCE_DIR
"""
import glob
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ompl_log_reader import read_log  # noqa: E402

PLANNERS = ["ours_rrt_star", "ours_rrt_star_in_turn", "ours_rrt_shortcut", "ours_joint", "ours_rrt_star_long", "paper_rrtstar"]
REQUIRED = {"time": "REAL", "solved": "BOOLEAN", "status": "ENUM", "solution_length": "REAL",
            "iterations": "INTEGER", "flyable": "BOOLEAN", "separated": "BOOLEAN", "path_overhead": "REAL"}


def case_class(path):
    for line in open(path):
        if line.startswith("class: "):
            return line.split(":", 1)[1].strip()
    return "unclassified"


def one_case_per_class(source_dir, into):
    seen = {}
    for path in sorted(glob.glob(os.path.join(source_dir, "scenarios", "rrt_cases", "*.yaml"))):
        seen.setdefault(case_class(path), path)
    os.makedirs(into)
    for path in seen.values():
        shutil.copy(path, into)
    return sorted(seen)


def load(db, log):
    """The rows ompl_benchmark_statistics.py would insert for one log."""
    db.execute("INSERT INTO experiments (name, totaltime, runcount, version) VALUES (?, ?, ?, ?)",
               (log["name"], log["total_time"], log["run_count"], log["version"]))
    experiment = db.execute("SELECT last_insert_rowid()").fetchone()[0]
    for p in log["planners"]:
        columns = {row[1] for row in db.execute("PRAGMA table_info(runs)")}
        for name, kind in p["properties"]:
            if name not in columns:
                db.execute("ALTER TABLE runs ADD %s %s" % (name, kind))
        names = ["experiment", "planner"] + [name for name, _ in p["properties"]]
        for run in p["runs"]:
            db.execute("INSERT INTO runs (%s) VALUES (%s)" % (",".join(names), ",".join("?" * len(names))),
                       [experiment, p["name"]] + run)


def check_log(path, expected_class, db):
    log = read_log(path)
    assert log["name"] == expected_class, (path, log["name"])
    assert log["version"] == "1.5.2", log["version"]
    assert log["enums"]["status"][6] == "Exact solution" and log["enums"]["status"][4] == "Timeout"
    assert [p["name"] for p in log["planners"]] == PLANNERS, [p["name"] for p in log["planners"]]
    for p in log["planners"]:
        assert dict(p["properties"]).items() >= REQUIRED.items(), (p["name"], p["properties"])
        assert len(p["runs"]) == log["run_count"] == 1, (p["name"], len(p["runs"]))
        run = dict(zip([name for name, _ in p["properties"]], p["runs"][0]))
        assert float(run["time"]) >= 0.0 and int(run["iterations"]) >= 0
        assert run["solved"] in ("0", "1") and run["status"] in ("4", "6")
        assert (run["solution_length"] is None) == (run["solved"] == "0"), run
    load(db, log)


def main(exe, source_dir):
    tmp = tempfile.mkdtemp(prefix="ompl_log_check_")
    try:
        classes = one_case_per_class(source_dir, os.path.join(tmp, "cases"))
        log = os.path.join(tmp, "logs", "bench.log")
        subprocess.run([exe, "bench-rrt", "--dir", os.path.join(tmp, "cases"), "--baseline-iterations", "20",
                        "--ompl-log", log, "--json"], check=True, stdout=subprocess.DEVNULL)
        written = [os.path.join(tmp, "logs", "bench_%s.log" % c) for c in classes]
        found = glob.glob(os.path.join(tmp, "logs", "*"))
        assert sorted(found) == sorted(written), found
        db = sqlite3.connect(":memory:")
        db.executescript("CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),"
                         " totaltime REAL, runcount INTEGER, version VARCHAR(128));"
                         "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experiment INTEGER,"
                         " planner VARCHAR(512));")
        for path, c in zip(written, classes):
            check_log(path, c, db)
        count = db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
        assert count == len(classes) * len(PLANNERS), count
        # A bad case: exit 2, one line naming file and key, no log.
        with open(os.path.join(tmp, "cases", "zz_bad.yaml"), "w") as f:
            f.write("class: x\nuavs:\n  - {id: 0, x_m: 0, y_m: 0, z_m: 300, heading_rad: 0, goal_x_m: 9, goal_y_m: 0}\n"
                    "traffic: []\n")
        bad_log = os.path.join(tmp, "bad", "bench.log")
        r = subprocess.run([exe, "bench-rrt", "--dir", os.path.join(tmp, "cases"), "--ompl-log", bad_log],
                           capture_output=True, text=True)
        assert r.returncode == 2, (r.returncode, r.stderr)
        assert "zz_bad.yaml:4:" in r.stderr and "traffic: the list is empty" in r.stderr, r.stderr
        assert not os.path.exists(os.path.join(tmp, "bad")), "nothing written"
    finally:
        shutil.rmtree(tmp)
    print("ompl logs of %d classes read" % len(classes))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
