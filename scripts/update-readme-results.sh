#!/usr/bin/env bash
# Copies README's result tables from the files scripts/reproduce.sh makes, so
# README's figures are never typed by hand:
#   - the deconfliction benchmark's overall table, from results/bench_rrt.md,
#     between the marker comments "soarsim bench-rrt overall";
#   - Table III, the table rows of results/table3.md, between the marker
#     comments "results/table3.md";
#   - the real flights, the table rows of results/real_flights.md, between the
#     marker comments "results/real_flights.md";
#   - the Python example's comparison, the table rows of results/python_policy.md,
#     between the marker comments "results/python_policy.md".
#
#   scripts/update-readme-results.sh           rewrite README.md (atomically)
#   scripts/update-readme-results.sh --check   exit 1 if README.md differs (CTest)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
/usr/bin/env python3 - "${1:-}" README.md results/bench_rrt.md results/table3.md results/real_flights.md \
  results/python_policy.md <<'PY'
import sys, pathlib
check, readme, bench, table3, flights, policy = sys.argv[1] == "--check", *map(pathlib.Path, sys.argv[2:])

def markers(name):
    return "<!-- %s: begin -->\n" % name, "<!-- %s: end -->" % name

def between(text, name, path):
    begin, end = markers(name)
    if begin not in text or end not in text:
        sys.exit("%s: no markers %r" % (path, name))
    s = text.index(begin) + len(begin)
    return s, text.index(end, s)

def replace(text, name, body):
    s, e = between(text, name, readme)
    return text[:s] + body + text[e:]

source = bench.read_text()
s, e = between(source, "soarsim bench-rrt overall", bench)
def table_rows(path):
    return "".join(l + "\n" for l in path.read_text().splitlines() if l.startswith("|"))

text = readme.read_text()
new = replace(replace(text, "soarsim bench-rrt overall", source[s:e]), "results/table3.md", table_rows(table3))
new = replace(new, "results/real_flights.md", table_rows(flights))
new = replace(new, "results/python_policy.md", table_rows(policy))
if check:
    if new != text:
        sys.exit("README.md's result tables differ from results/bench_rrt.md, results/table3.md, "
                 "results/real_flights.md or results/python_policy.md: "
                 "run scripts/update-readme-results.sh (scripts/reproduce.sh does)")
    sys.exit(0)
tmp = readme.with_suffix(".md.tmp")
tmp.write_text(new)
tmp.replace(readme)
PY
[[ "${1:-}" == "--check" ]] || git --no-pager diff --stat -- README.md || true
