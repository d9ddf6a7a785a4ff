#!/usr/bin/env bash
# Copies the deconfliction benchmark's overall table from results/bench_rrt.md
# (made by scripts/reproduce.sh) into README.md, between the marker comments
# "soarsim bench-rrt overall", so README's figures are never typed by hand.
# DeconflictionBenchmark.ReadmeFiguresAreResultsBenchRrt checks that they agree.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
/usr/bin/env python3 - README.md results/bench_rrt.md <<'PY'
import sys, pathlib
marker = "soarsim bench-rrt overall"
begin, end = "<!-- %s: begin -->\n" % marker, "<!-- %s: end -->" % marker
def block(text):
    s, e = text.index(begin) + len(begin), text.index(end)
    return s, e
readme, results = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
source = results.read_text()
s, e = block(source)
table = source[s:e]
text = readme.read_text()
s, e = block(text)
tmp = readme.with_suffix(".md.tmp")
tmp.write_text(text[:s] + table + text[e:])
tmp.replace(readme)
PY
git --no-pager diff --stat -- README.md || true
