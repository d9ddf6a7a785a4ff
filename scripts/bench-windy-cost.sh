#!/usr/bin/env bash
# The cost of wind (issue 14's target: the 24-minute single-UAV mission with wind
# and turbulence costs at most 15 % more than without), in instructions counted by
# callgrind, which do not vary with the machine's load as wall times do here.
# Each benchmark runs once under callgrind (BM_Mission24Min, BM_Mission24MinWindy);
# the binary's start (a run with no benchmark) is taken off both.
#
#   scripts/bench-windy-cost.sh
#
# Prints a Markdown table. Counts depend on the compiler and on which libm
# variants the CPU selects, so compare them within one machine.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" --bench
bench="$root/build/bench/soarsim_bench"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
count() {  # count FILTER: instructions of one run of the benchmarks FILTER matches
  valgrind --tool=callgrind --callgrind-out-file="$work/out" "$bench" --benchmark_filter="$1" \
    --benchmark_min_time=0 >/dev/null 2>"$work/log" || { cat "$work/log" >&2; exit 1; }
  callgrind_annotate "$work/out" 2>/dev/null | awk '/PROGRAM TOTALS/ { gsub(",", "", $1); print $1 }'
}
start=$(count '^none$')
calm=$(count '^BM_Mission24Min$')
windy=$(count '^BM_Mission24MinWindy$')
awk -v s="$start" -v c="$calm" -v w="$windy" 'BEGIN {
  printf "| mission (24 min, one UAV) | instructions |\n|---|---|\n"
  printf "| calm | %.1f M |\n| 6 m/s power-law wind, 1 m/s gusts | %.1f M |\n", (c - s) / 1e6, (w - s) / 1e6
  printf "\nwindy / calm: %.3f (%+.1f %%; the binary'"'"'s start, %.1f M, taken off both)\n",
         (w - s) / (c - s), 100 * ((w - s) / (c - s) - 1), s / 1e6
}'
