#!/usr/bin/env bash
# results/wind.md (issue 14): Table III's scenario in wind and turbulence, and
# with each thermal model, from parameter sweeps (soarsim sweep --set) tabulated
# by soarsim table. Called by scripts/reproduce.sh; sweeps go under
# results/sweeps/wind*/ (not checked in).
#
#   scripts/wind-results.sh [--jobs J]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=$(nproc)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "wind-results.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
soarsim=./build/soarsim
scenario=scenarios/paper_table3.yaml
sweeps=results/sweeps
metrics=elapsed_s,mission_complete,thermals_detected,wind_estimate_error_mps,separation_losses,uavs_failed
direction=0.7  # toward north-east of east, across the area's diagonal

sweep() {  # sweep NAME --set ...: a clean sweep of the scenario
  local name=$1; shift
  rm -rf "$sweeps/$name" "$sweeps/$name.log"
  mkdir -p "$sweeps"
  "$soarsim" sweep "$scenario" "$@" --jobs "$jobs" --out "$sweeps/$name" >/dev/null 2>"$sweeps/$name.log" ||
    { cat "$sweeps/$name.log" >&2; exit 1; }
}
sweep wind --set atmosphere.wind.speed_mps=0,3,6 --set atmosphere.wind.direction_rad=$direction
sweep wind_still_thermals --set atmosphere.wind.speed_mps=6 --set atmosphere.wind.direction_rad=$direction \
  --set atmosphere.wind.thermals_drift=false
sweep wind_turbulence --set atmosphere.wind.speed_mps=3 --set atmosphere.wind.direction_rad=$direction \
  --set atmosphere.wind.turbulence.std_mps=0,1,2
sweep wind_boundary --set atmosphere.wind.speed_mps=6 --set atmosphere.wind.direction_rad=$direction \
  --set thermals.boundary=periodic,open
sweep wind_lean --set atmosphere.wind.speed_mps=6 --set atmosphere.wind.direction_rad=$direction \
  --set atmosphere.wind.profile=power_law --set atmosphere.wind.thermals_lean=false,true
sweep thermal_models --set thermals.model=paper,allen,gaussian,lenschow,bubble
# The lone UAV, the one that fails in a wind, on 100 runs: ten are too few to
# tell a rate of failure from luck.
sweep wind_lone --uavs 1 --runs 100 --set atmosphere.wind.speed_mps=0,3,6 --set atmosphere.wind.direction_rad=$direction

table() { "$soarsim" table "$sweeps/$1" --metrics "$metrics" "${@:2}"; }
out=results/wind.md
{
  cat <<MD
# Table III in wind, in turbulence, and with each thermal model

Made by \`scripts/wind-results.sh\` (called by \`scripts/reproduce.sh\`): parameter
sweeps of \`$scenario\` (1 to 5 UAVs, ten runs each; run seeds depend on the run
index only, so every setting sees the same starts and thermals: paired
comparisons), tabulated by \`soarsim table\`. The wind blows toward
$direction rad (counter-clockwise from east); thermals drift with the mean wind
of their column unless said otherwise, and the field's boundary is periodic (a
thermal that drifts out of the area re-enters at the opposite edge, so the area
keeps its thermals in a wind).

Metrics: \`elapsed_s\` is the mission time (the time of the last PoI visit, or
the end of the run when it did not complete); \`mission_complete\` the share of
runs that visited every PoI with no UAV lost; \`thermals_detected\` distinct true
thermals detected; \`wind_estimate_error_mps\` the mean error of the UAVs' wind
estimates (from their circles and from 30 s windows of straight flight) against
the true mean wind at their altitude (runs
with no estimate left out: their count is the \`runs\` column); \`separation_losses\`
losses of separation in the simulated flight; \`uavs_failed\` land-outs (UAVs
below the minimum altitude).

## Wind 0, 3 and 6 m/s

MD
  table wind --by atmosphere.wind.speed_mps,uavs --against atmosphere.wind.speed_mps=0
  cat <<MD

## The lone UAV on 100 runs

The same three winds, one UAV, 100 runs each (ten runs say little about a
failure rate of a few in a hundred).

MD
  "$soarsim" table "$sweeps/wind_lone" --metrics mission_complete,uavs_failed,elapsed_s,thermal_climbs,thermals_detected,min_altitude_m \
    --by atmosphere.wind.speed_mps --against atmosphere.wind.speed_mps=0
  cat <<MD

## 6 m/s with thermals that do not drift

The same wind, the thermals held where they are: what the wind costs the
gliders' flight alone, without the thermals drifting past them.

MD
  table wind_still_thermals --by uavs
  cat <<MD

## Turbulence in a 3 m/s wind

Gusts of each horizontal component with standard deviation 0, 1 and 2 m/s
(\`atmosphere.wind.turbulence.std_mps\`; length scale 300 m, time scale 30 s).

MD
  table wind_turbulence --by atmosphere.wind.turbulence.std_mps,uavs --against atmosphere.wind.turbulence.std_mps=0
  cat <<MD

## 6 m/s: a periodic boundary against an open one

With an open boundary the thermals drift out of the area and only births
(about five in 24 minutes) replace them.

MD
  table wind_boundary --by thermals.boundary,uavs --against thermals.boundary=periodic
  cat <<MD

## 6 m/s in a shear: thermals upright and leaning

A power-law profile (6 m/s at 10 m, exponent 1/7); with
\`atmosphere.wind.thermals_lean\` the centre at height z is carried
(integral of W - W_column from 0 to z) / w* from the column's.

MD
  table wind_lean --by atmosphere.wind.thermals_lean,uavs --against atmosphere.wind.thermals_lean=false
  cat <<MD

## Each thermal model, in still air

\`thermals.model\`: the paper's reading of Allen (its Table I peak), Allen's
own, ArduPilot SITL's Gaussian, Lenschow's (widening with height) and the
bubble (a toroidal bubble rising from the ground once).

MD
  table thermal_models --by thermals.model,uavs --against thermals.model=paper
} > "$out.tmp"
mv "$out.tmp" "$out"
