"""A minimal reader of OMPL benchmark logs (ompl::tools::Benchmark's text
format), following the grammar that OMPL's scripts/ompl_benchmark_statistics.py
reads into Planner Arena's SQLite database: written for our tests, not taken
from OMPL.

    read_log(path) -> dict(version, name, host, date, setup, cpuinfo, seed,
                           time_limit, memory_limit, run_count, total_time,
                           enums: {name: [values]},
                           planners: [dict(name, settings: [lines],
                                           properties: [(name, type)],
                                           runs: [[value or None]])])
"""


class LogError(Exception):
    pass


class _Lines:
    def __init__(self, text):
        self.lines = text.split("\n")
        self.i = 0

    def peek(self):
        return self.lines[self.i] if self.i < len(self.lines) else None

    def next(self):
        line = self.peek()
        if line is None:
            raise LogError("unexpected end of log")
        self.i += 1
        return line

    def value(self, what, index, expected):
        """The token at index of the next line, whose tokens at expected's
        indices must be expected's (as readRequiredLogValue)."""
        tokens = self.next().split()
        for k, token in expected.items():
            if len(tokens) <= abs(k) - (k < 0) or tokens[k] != token:
                raise LogError("expected %s, line %d: %r" % (what, self.i, self.lines[self.i - 1]))
        return tokens[index]

    def optional_value(self, index, expected):
        start = self.i
        try:
            return self.value("", index, expected)
        except LogError:
            self.i = start
            return None

    def multiline(self, required):
        if not (self.peek() or "").startswith("<<<|"):
            if required:
                raise LogError("expected <<<| at line %d" % (self.i + 1))
            return None
        self.next()
        value = []
        while not self.peek().startswith("|>>>"):
            value.append(self.next())
        self.next()
        return "\n".join(value)


def _header(r):
    log = {}
    log["version"] = r.optional_value(-1, {1: "version"})
    log["name"] = r.value("experiment name", -1, {0: "Experiment"})
    count = int(r.optional_value(0, {-2: "experiment", -1: "properties"}) or 0)
    log["properties"] = [r.next().split(" = ") for _ in range(count)]
    log["host"] = r.value("hostname", -1, {0: "Running"})
    line = r.next()
    if not line.startswith("Starting"):
        raise LogError("expected Starting at")
    log["date"] = " ".join(line.split()[2:])
    log["setup"] = r.multiline(True)
    log["cpuinfo"] = r.multiline(False)
    log["seed"] = r.value("random seed", 0, {-2: "random", -1: "seed"})
    log["time_limit"] = float(r.value("time limit", 0, {-3: "seconds", -2: "per", -1: "run"}))
    log["memory_limit"] = float(r.value("memory limit", 0, {-3: "MB", -2: "per", -1: "run"}))
    runs = r.optional_value(0, {-3: "runs", -2: "per", -1: "planner"})
    log["run_count"] = int(runs) if runs is not None else -1
    log["total_time"] = float(r.value("total time", 0, {-3: "collect", -2: "the", -1: "data"}))
    enums = int(r.optional_value(0, {-2: "enum"}) or 0)
    log["enums"] = {}
    for _ in range(enums):
        fields = r.next().split("|")
        log["enums"][fields[0]] = fields[1:]
    return log


def _planner(r):
    p = {"name": r.next()}
    p["settings"] = [r.next() for _ in range(int(r.next().split()[0]))]
    p["properties"] = []
    for _ in range(int(r.next().split()[0])):
        field = r.next().split()
        p["properties"].append(("_".join(field[:-1]), field[-1]))
    p["runs"] = []
    for _ in range(int(r.next().split()[0])):
        values = r.next().split("; ")[:-1]
        if len(values) != len(p["properties"]):
            raise LogError("%s: a run has %d values for %d properties" % (p["name"], len(values), len(p["properties"])))
        p["runs"].append([None if v in ("", "nan", "inf") else v for v in values])
    end = r.next().strip()
    if end != ".":
        raise LogError("%s: progress data are not read by this reader (got %r)" % (p["name"], end))
    return p


def read_log(path):
    with open(path) as f:
        r = _Lines(f.read())
    log = _header(r)
    planners = int(r.value("planner count", 0, {-1: "planners"}))
    log["planners"] = [_planner(r) for _ in range(planners)]
    return log
