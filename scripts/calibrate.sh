#!/usr/bin/env bash
# The calibration of the values the paper leaves open (issue 13), in two stages:
# a sweep of scenarios/paper_table3.yaml over a grid of them, ten runs of 1 to 5
# UAVs at each point (the runs Table III uses: the same seeds); then rounds of a
# local search: around the best point so far, each numeric value half a grid step
# to either side with the others held (scripts/results.py refine prints a round's
# sweeps, leaving out points already run), until a round has nothing left to try
# or four rounds have run. Then
# results/calibration.md (the grid, the criterion, the best points, the second
# stage, the fit's residual per UAV count, and Table II as a held-out check) and
# results/sensitivity.md, by scripts/results.py.
#
#   scripts/calibrate.sh [--jobs J] [--mpi N]
#
# (run by scripts/reproduce.sh; about 6 min on 2 cores). --mpi N runs every sweep
# under mpirun -n N, one thread per rank: the tables are the same as on threads.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc)
launch=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --mpi)
      launch=(mpirun -n "$2" --oversubscribe)
      [[ $(id -u) -eq 0 ]] && launch+=(--allow-run-as-root)
      jobs=1; shift 2 ;;
    *) echo "calibrate.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
cd "$root"
sweep=results/sweeps/calibration
grid=(
  --set thermals.radius_m=120,140,160
  --set 'environment={width_m: 2400, height_m: 2400},{width_m: 2600, height_m: 2600},{width_m: 2800, height_m: 2800}'
  --set uavs.z_m=1100,1300
  --set 'thermals.max_altitude_m=[1000, 1600],[1200, 2000]'
  --set planner.climb_ceiling_m=1200,1400
  --set detection.h_threshold_m=2,3
  --set thermals.model=paper,allen
)
shown() {  # arguments as one would type them
  local out="" a
  for a in "$@"; do [[ "$a" == *" "* ]] && out+=" '$a'" || out+=" $a"; done
  echo "${out# }"
}
"${launch[@]}" ./build/soarsim sweep scenarios/paper_table3.yaml "${grid[@]}" --jobs "$jobs" --out "$sweep"

# The second stage: rounds of half steps around the best point so far, until no
# value has a point left to try around it (at most max_rounds rounds).
max_rounds=4
refined=()
for round in $(seq 1 "$max_rounds"); do
  stage=$(/usr/bin/python3 scripts/results.py refine "$sweep" --earlier "${refined[@]}")  # fails the script if refine does
  [[ -z "$stage" ]] && break
  while IFS=$'\t' read -r -a line; do
    [[ ${#line[@]} -eq 0 ]] && continue
    out="results/sweeps/calibration_refine/round${round}_${line[0]}"
    # (stdin is the round's lines: mpirun would forward it to the ranks)
    "${launch[@]}" ./build/soarsim sweep scenarios/paper_table3.yaml "${line[@]:1}" --jobs "$jobs" --out "$out" < /dev/null
    refined+=("$out")
  done <<< "$stage"
done

/usr/bin/python3 scripts/results.py calibration "$sweep" results/calibration.md results/sensitivity.md \
  --made-by "scripts/calibrate.sh: soarsim sweep scenarios/paper_table3.yaml $(shown "${grid[@]}")" \
  --scenario scenarios/paper_table3.yaml --single-uav results/runs/paper_single_uav.h5 \
  --refine "${refined[@]}" --refine-made-by "scripts/results.py refine $sweep --earlier DIRS... | (one line per value: KEY ARGS...) soarsim sweep scenarios/paper_table3.yaml ARGS... --out results/sweeps/calibration_refine/roundR_KEY, up to $max_rounds rounds"
