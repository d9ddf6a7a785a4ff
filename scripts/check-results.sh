#!/usr/bin/env bash
# Is results/ fresh? Remakes it with scripts/reproduce.sh in a temporary copy of
# this tree (its tracked files as they are now, results/ emptied, so that every
# result must be remade; build/ shared, so nothing is rebuilt) and compares the
# copy's results/ with this tree's, file by file (scripts/results_fresh.py:
# byte for byte, but for the wall-clock fields its one rule names). Exit status 1
# names each stale file; this tree is left untouched.
#
#   scripts/check-results.sh [--jobs J] [--keep DIR]
#
# --keep DIR leaves the copy there (to see what changed, or to take its results/).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=$(nproc)
keep=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    *) echo "check-results.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

"$root/scripts/setup.sh" --results
if [[ -n "$keep" ]]; then
  rm -rf "$keep"
  mkdir -p "$keep"
  copy=$(cd "$keep" && pwd)
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  copy="$work/tree"
  mkdir -p "$copy"
fi
git ls-files -z | grep -zv '^results/' | tar --null -T - -cf - | tar -xf - -C "$copy"
ln -s "$root/build" "$copy/build"
# The copy's git commands (the commit reproduce.sh records) read this repository.
GIT_DIR="$root/.git" "$copy/scripts/reproduce.sh" --jobs "$jobs"
build/soarsim schema --json > "$copy/schema.json"
/usr/bin/python3 scripts/results_fresh.py results "$copy/results" "$copy/schema.json"
