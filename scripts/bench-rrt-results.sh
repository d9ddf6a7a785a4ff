#!/usr/bin/env bash
# The deconfliction benchmark's results (scripts/reproduce.sh runs this):
# results/bench_rrt.md (the command, the machine, the date, then the same-run
# comparison of every planner on the same cases, by class and overall, the
# anytime curve, and the note on the paper's own figure) and the OMPL benchmark
# logs results/bench_rrt_<class>.log (for ompl_benchmark_statistics.py and
# Planner Arena); then README's table is copied from results/bench_rrt.md.
#
#   scripts/bench-rrt-results.sh      (from a built tree: build/soarsim)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
# On two threads: no plan depends on the order in which they make their
# nearest-neighbour structures (planner/src/ordered_neighbours.hpp), so the
# deterministic columns are those of one thread.
command=(./build/soarsim bench-rrt --dir scenarios/rrt_cases --baseline-iterations 2000 --jobs 2
         --ompl-log results/bench_rrt.log)
tables=$("${command[@]}")
cpu=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo)
ompl=$(dpkg-query -W -f '${Version}' libompl-dev 2>/dev/null || pkg-config --modversion ompl 2>/dev/null || echo unknown)
mkdir -p results
cat > results/bench_rrt.md.tmp <<MD
# Deconfliction benchmark (soarsim bench-rrt)

    ${command[*]#./build/}

Made by scripts/bench-rrt-results.sh (run by scripts/reproduce.sh) on $(date -u +%Y-%m-%d) at commit
$(git rev-parse --short HEAD 2>/dev/null || echo unknown); machine: ${cpu:-unknown CPU}, $(nproc) cores;
OMPL ${ompl}. OMPL benchmark logs of the same run: results/bench_rrt_<class>.log.

## Same run: every planner on the same cases, on this machine

Solved, flyable, separated, overhead and iterations are deterministic; the
times are wall-clock (seconds) and vary from run to run.

${tables}

## The paper's figure is not one of these rows

The paper reports 2.53 s +- 1.5 s for its RRT*, measured on its own cases on an
Intel i5-2410M. Neither the cases nor the machine are these, so that figure is
not comparable with the same-run rows above: the comparison is paper_rrtstar
(the paper's planner as its section V describes it) against ours, in one run.
MD
mv results/bench_rrt.md.tmp results/bench_rrt.md
"$root/scripts/update-readme-results.sh"
