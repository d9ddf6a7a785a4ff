#!/usr/bin/env bash
# Same-run benchmark comparison of this tree with another commit (issue 18).
#
#   scripts/bench-compare.sh [BASE] [--rounds R] [--repetitions K] [--min-time S]
#                            [--filter REGEX] [--out FILE.json] [--gate]
#
# BASE (default HEAD^, the previous commit on main) is checked out in a git
# worktree of its own, build-bench/base, and only its benchmark executable is
# built there, in build-bench/base/build: the folder is kept between calls and
# every build goes through ccache (scripts/setup.sh), so a base that differs in a
# few files costs those files, not a full build. This tree is built in build/.
#
# Both executables then run every benchmark they share, interleaved: for each
# benchmark, R rounds (default 9) of K repetitions (default 1; each at least S
# seconds of iterations, default 0.2, Google Benchmark's --benchmark_min_time),
# the order of the two alternating from round to round, so that both meet the
# same load on a shared machine, whose speed drifts within seconds. The
# repetitions are pooled (R x K per side; Google Benchmark's U test wants at least 9) and handed to Google Benchmark's own compare.py
# (Debian's libbenchmark-tools), which prints per benchmark the change of the
# median and the U test's p-value. Written: build-bench/compare/{base,current,diff}.json,
# or --out FILE.json for compare.py's report.
#
# --gate (what .ci/run uses): exit 1 on a clear regression only. A benchmark
# fails when its median real time is more than 25 % above the base's with
# p < 0.01; the benchmarks that fail are run again, interleaved, and fail the gate
# only if the second run confirms it. A regression that is intended is accepted
# by a line in a commit message between BASE and HEAD:
#     Bench-regression: BM_EngineSteps/1: why it is slower and why that is right
# Exit status 2: a bad option or a BASE that is not a commit.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

base_ref=HEAD^
rounds=9
repetitions=1
min_time=0.2
filter=.
out=""
gate=0
base_given=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --repetitions) repetitions="$2"; shift 2 ;;
    --min-time) min_time="$2"; shift 2 ;;
    --filter) filter="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --gate) gate=1; shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "bench-compare.sh: unknown option $1" >&2; exit 2 ;;
    *)
      if [[ $base_given -eq 1 ]]; then echo "bench-compare.sh: one BASE only (got $1 too)" >&2; exit 2; fi
      base_ref="$1"; base_given=1; shift ;;
  esac
done
for n in "$rounds" "$repetitions"; do
  if ! [[ "$n" =~ ^[1-9][0-9]*$ ]]; then
    echo "bench-compare.sh: --rounds and --repetitions take a positive whole number (got $n)" >&2
    exit 2
  fi
done
if ! [[ "$min_time" =~ ^[0-9]*\.?[0-9]+$ ]]; then
  echo "bench-compare.sh: --min-time takes seconds, such as 0.1 (got $min_time)" >&2
  exit 2
fi
if ! base=$(git rev-parse --verify --quiet "${base_ref}^{commit}"); then
  echo "bench-compare.sh: BASE $base_ref is not a commit of this repository" >&2
  exit 2
fi
head=$(git rev-parse HEAD)

stage() { echo "== bench-compare: $*" >&2; }

stage "this tree (build/)"
"$root/scripts/setup.sh" --bench
current_exe="$root/build/bench/soarsim_bench"

stage "base $(git rev-parse --short "$base") (build-bench/base)"
worktree="$root/build-bench/base"
git worktree prune
if [[ -d "$worktree" ]] && git -C "$worktree" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  # Only the files that differ are rewritten (and get a new time), so make
  # rebuilds those alone.
  git -C "$worktree" checkout --quiet --detach "$base"
else
  rm -rf "$worktree"
  mkdir -p "$root/build-bench"
  git worktree add --quiet --detach "$worktree" "$base"
fi
# The same layout as this tree (root/build), so that ccache, with the tree's
# root as base folder, sees the same relative paths and hits for unchanged files.
export CCACHE_BASEDIR="$worktree"
if [[ ! -f "$worktree/build/CMakeCache.txt" ]]; then
  cmake -S "$worktree" -B "$worktree/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DSOARSIM_BUILD_TESTS=OFF >&2
fi
cmake --build "$worktree/build" -j "$(nproc)" --target soarsim_bench >&2
base_exe="$worktree/build/bench/soarsim_bench"

work="$root/build-bench/compare"
mkdir -p "$work"
[[ -n "$out" ]] || out="$work/diff.json"
messages="$work/commit-messages.txt"
git log --format=%B "$base..$head" > "$messages"

stage "running the two interleaved ($rounds rounds x $repetitions repetitions per benchmark)"
compare=(/usr/bin/python3 "$root/scripts/bench_compare.py"
         --base "$base_exe" --current "$current_exe" --rounds "$rounds" --repetitions "$repetitions"
         --min-time "$min_time"
         --filter="$filter" --work "$work" --out "$out"
         --base-name "$(git rev-parse --short "$base")" --current-name "$(git rev-parse --short "$head")")
if [[ $gate -eq 1 ]]; then
  compare+=(--gate --commit-messages "$messages")
fi
"${compare[@]}"
