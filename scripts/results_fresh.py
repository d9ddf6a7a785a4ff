#!/usr/bin/python3
"""Is results/ fresh? Compares the checked-in results/ with one remade by
scripts/reproduce.sh (scripts/check-results.sh makes it), file by file.

    scripts/results_fresh.py CHECKED_IN_DIR REMADE_DIR SCHEMA.json
    scripts/results_fresh.py --masked FILE SCHEMA.json     (FILE as compared)

(SCHEMA.json: `soarsim schema --json`, whose wall_clock flags name the summary's
wall-clock columns.)

Every file must be remade (a file reproduce.sh does not make is an error, and
so is one it makes that is not checked in), and the same, byte for byte, once
what the clock decides is masked on both sides. That rule is WALL_CLOCK below,
and nowhere else: the wall-clock columns and lines of the few files that record
times; everything else (tables, figures, KML, the deterministic columns of
those files) must match exactly. Exit status 1 names each stale file.
"""

import csv
import fnmatch
import io
import json
import os
import re
import sys

# What reproduce.sh leaves in results/ that is not a result (ignored by git too).
NOT_RESULTS = ("runs", "sweeps")

MASK = "<wall clock>"


def markdown_columns(*names):
    """Masks the cells of the named columns in every markdown table."""
    wanted = set(names)

    def mask(text, schema=None):
        out, masked = [], set()
        for line in text.split("\n"):
            if not line.startswith("|"):
                masked = set()
                out.append(line)
                continue
            cells = line.split("|")
            stripped = [c.strip() for c in cells]
            if not masked and wanted & set(stripped):
                masked = {i for i, c in enumerate(stripped) if c in wanted}
            elif masked and not all(set(c) <= set("-: ") for c in stripped[1:-1]):
                cells = [(" %s " % MASK if i in masked else c) for i, c in enumerate(cells)]
            out.append("|".join(cells))
        return "\n".join(out)

    return mask


def summary_wall_clock(schema):
    """The /summary fields the schema marks as wall clock (soarsim schema --json)."""
    return {f["name"] for o in schema if o["path"] == "/summary" for f in o["fields"] if f["wall_clock"]}


def csv_columns(names):
    """Masks the named columns (a set, or a function of the schema giving one) of
    a CSV file with a header row."""

    def mask(text, schema):
        if callable(names):
            wanted = names(schema)
        else:
            wanted = names
        # A swept value may hold commas ("{width_m: 2600, height_m: 2600}", quoted):
        # the csv module splits the rows and writes them back as they were quoted.
        rows = list(csv.reader(io.StringIO(text, newline="")))
        if not rows:
            return text
        masked = {i for i, name in enumerate(rows[0]) if name in wanted}
        out = io.StringIO(newline="")
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(rows[0])
        for row in rows[1:]:
            writer.writerow([MASK if i in masked else c for i, c in enumerate(row)])
        return out.getvalue()

    return mask


def lines(*patterns):
    """Masks every match of the patterns (regular expressions, line by line)."""
    compiled = [re.compile(p) for p in patterns]

    def mask(text, schema=None):
        for p in compiled:
            text = p.sub(MASK, text)
        return text

    return mask


def ompl_log(text, schema=None):
    """An OMPL benchmark log (ompl::tools::Benchmark's format): the machine, the
    start, the collection time and each run's `time` property."""
    text = lines(r"(?m)^Running on .*$", r"(?m)^Starting at .*$",
                 r"(?m)^[0-9.e+-]+ seconds spent to collect the data$")(text)
    # The second <<<| ... |>>> block is the machine's description (the first, the command).
    blocks = list(re.finditer(r"(?ms)^<<<\|\n(.*?)\n\|>>>$", text))
    if len(blocks) > 1:
        text = text[: blocks[1].start(1)] + MASK + text[blocks[1].end(1):]
    out, properties, in_properties, time_index = [], 0, False, None
    for line in text.split("\n"):
        m = re.match(r"^(\d+) properties for each run$", line)
        if m:
            properties, in_properties, names = int(m.group(1)), True, []
            out.append(line)
            continue
        if in_properties:
            names.append(line.rsplit(" ", 1)[0])
            if len(names) == properties:
                in_properties = False
                time_index = names.index("time") if "time" in names else None
            out.append(line)
            continue
        if time_index is not None and re.match(r"^[^;]*(; [^;]*)+; $", line):
            fields = line.split("; ")
            fields[time_index] = MASK
            line = "; ".join(fields)
        out.append(line)
    return "\n".join(out)


def chain(*masks):
    def mask(text, schema=None):
        for m in masks:
            text = m(text, schema)
        return text

    return mask


# The one rule: per file name, what the clock (or the day, the commit, the
# machine) decides. Files not named here must match byte for byte.
WALL_CLOCK = {
    "REPRODUCE.md": lines(r"(?m)^Last run .*$", r"(?m)^on \d+ cores: .*$", r"(?m)^Table III sweep .* s wall\.$"),
    "table3_runs.csv": csv_columns(summary_wall_clock),
    "summary.csv": csv_columns(summary_wall_clock),  # a sweep's (.ci/run compares two)
    "bench_rrt.md": chain(lines(r"(?m)^Made by scripts/bench-rrt-results\.sh .* on .*$",
                                r"(?m)^[0-9a-f]{7,}; machine: .*$"),
                          markdown_columns("mean_s", "std_s", "median_s", "p95_s")),
    "bench_rrt_*.log": ompl_log,
}


def rule_for(name):
    for pattern, mask in WALL_CLOCK.items():
        if fnmatch.fnmatch(name, pattern):
            return mask
    return None


def files(folder):
    found = set()
    for dirpath, dirnames, filenames in os.walk(folder):
        rel = os.path.relpath(dirpath, folder)
        if rel == ".":
            dirnames[:] = [d for d in dirnames if d not in NOT_RESULTS]
        for f in filenames:
            found.add(os.path.normpath(os.path.join(rel, f)))
    return found


def first_difference(a, b):
    for i, (x, y) in enumerate(zip(a.split("\n"), b.split("\n"))):
        if x != y:
            return "line %d: checked in %r, remade %r" % (i + 1, x[:120], y[:120])
    return "lengths differ"


def masked(path, schema):
    with open(path, "rb") as f:
        text = f.read().decode()
    mask = rule_for(os.path.basename(path))
    return mask(text, schema) if mask else text


def main(argv):
    if len(argv) == 4 and argv[1] == "--masked":
        with open(argv[3]) as f:
            sys.stdout.write(masked(argv[2], json.load(f)))
        return 0
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    checked_in, remade = argv[1], argv[2]
    with open(argv[3]) as f:
        schema = json.load(f)
    kept, made = files(checked_in), files(remade)
    stale = []
    for name in sorted(kept - made):
        stale.append("results/%s: not made by scripts/reproduce.sh" % name)
    for name in sorted(made - kept):
        stale.append("results/%s: made by scripts/reproduce.sh but not checked in" % name)
    for name in sorted(kept & made):
        with open(os.path.join(checked_in, name), "rb") as f:
            a = f.read()
        with open(os.path.join(remade, name), "rb") as f:
            b = f.read()
        if a == b:
            continue
        mask = rule_for(os.path.basename(name))
        if mask is None:
            stale.append("results/%s: differs from what scripts/reproduce.sh makes now%s" % (
                name, "" if b"\0" in a + b else " (%s)" % first_difference(a.decode(errors="replace"),
                                                                            b.decode(errors="replace"))))
            continue
        ma, mb = mask(a.decode(), schema), mask(b.decode(), schema)
        if ma != mb:
            stale.append("results/%s: differs from what scripts/reproduce.sh makes now, wall-clock fields aside (%s)"
                         % (name, first_difference(ma, mb)))
    for s in stale:
        print("stale: " + s)
    if stale:
        print("results/ is stale: run scripts/reproduce.sh and commit what it changes")
        return 1
    print("results/ is fresh: %d files, each as scripts/reproduce.sh makes it (wall-clock fields aside)" % len(kept))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
