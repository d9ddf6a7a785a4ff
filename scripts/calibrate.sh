#!/usr/bin/env bash
# The calibration of the values the paper leaves open (issue 13), in two stages:
# a sweep of scenarios/paper_table3.yaml over a grid of them, ten runs of 1 to 5
# UAVs at each point (the runs Table III uses: the same seeds); then, around the
# grid's best point, each numeric value half a grid step to either side with the
# others held (scripts/results.py refine prints those sweeps). Then
# results/calibration.md (the grid, the criterion, the best points, the second
# stage, the fit's residual per UAV count, and Table II as a held-out check) and
# results/sensitivity.md, by scripts/results.py.
#
#   scripts/calibrate.sh [--jobs J]     (run by scripts/reproduce.sh; about 5 min on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc)
[[ "${1:-}" == "--jobs" ]] && jobs="$2"
cd "$root"
sweep=results/sweeps/calibration
grid=(
  --set thermals.radius_m=120,140,160
  --set 'environment={width_m: 2400, height_m: 2400},{width_m: 2600, height_m: 2600},{width_m: 2800, height_m: 2800}'
  --set uavs.z_m=900,1100,1300
  --set planner.climb_ceiling_m=1200,1400
  --set detection.h_threshold_m=2,3
  --set thermals.model=paper,allen
)
shown() {  # arguments as one would type them
  local out="" a
  for a in "$@"; do [[ "$a" == *" "* ]] && out+=" '$a'" || out+=" $a"; done
  echo "${out# }"
}
./build/soarsim sweep scenarios/paper_table3.yaml "${grid[@]}" --jobs "$jobs" --out "$sweep"

refined=()
stage_two=$(/usr/bin/python3 scripts/results.py refine "$sweep")  # fails the script if refine does
while IFS=$'\t' read -r -a line; do
  [[ ${#line[@]} -eq 0 ]] && continue
  key="${line[0]}"
  out="results/sweeps/calibration_refine/$key"
  ./build/soarsim sweep scenarios/paper_table3.yaml "${line[@]:1}" --jobs "$jobs" --out "$out"
  refined+=("$out")
done <<< "$stage_two"

/usr/bin/python3 scripts/results.py calibration "$sweep" results/calibration.md results/sensitivity.md \
  --made-by "scripts/calibrate.sh: soarsim sweep scenarios/paper_table3.yaml $(shown "${grid[@]}")" \
  --scenario scenarios/paper_table3.yaml --single-uav results/runs/paper_single_uav.h5 \
  --refine "${refined[@]}" --refine-made-by "scripts/results.py refine $sweep | (one line per value: KEY ARGS...) soarsim sweep scenarios/paper_table3.yaml ARGS... --out results/sweeps/calibration_refine/KEY"
