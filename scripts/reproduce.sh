#!/usr/bin/env bash
# Reproduces everything checked in under results/ from the paper's scenarios
# (paper section VI): Tables II and III, Figures 6 to 8, the calibration of the
# open values (scripts/calibrate.sh), Table III in wind and with each thermal
# model (scripts/wind-results.sh: results/wind.md), the La Cartuja KML, and
# the detection quality table (soarsim bench-detect), the real flights' table and
# figure (soarsim real-flights, soarsim igc), and the deconfliction
# benchmark (soarsim bench-rrt: results/bench_rrt.md, its OMPL logs, README's table).
#
#   scripts/reproduce.sh [--jobs J]
#
# Runs and sweep files go under results/runs/ and results/sweeps/ (not checked
# in); the tables, figures and KML are written into results/ and
# results/REPRODUCE.md records the command and how long it took.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    *) echo "reproduce.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
"$root/scripts/setup.sh" --results
cd "$root"
start=$(date +%s.%N)
soarsim=./build/soarsim
py=(/usr/bin/python3 scripts/results.py)
runs=results/runs
sweep=results/sweeps/table3
mkdir -p "$runs"

# Each step is announced with the wall time the previous one took.
step_start=""
step() {
  local now; now=$(date +%s.%N)
  [[ -n "$step_start" ]] && awk -v a="$step_start" -v b="$now" 'BEGIN { printf "   (%.1f s)\n", b - a }' >&2
  step_start=$now
  echo "== $*" >&2
}

step "single UAV (Table II, Figs. 6 and 7)"
"$soarsim" run scenarios/paper_single_uav.yaml --out "$runs/paper_single_uav.h5"
"$soarsim" field scenarios/paper_single_uav.yaml --time 600 --out "$runs/paper_single_uav_field_t600.h5"
"${py[@]}" table2 "$runs/paper_single_uav.h5" results/table2.md
"${py[@]}" trajectory "$runs/paper_single_uav.h5" "$runs/paper_single_uav_field_t600.h5" \
  results/fig6_single_uav.png --title "One UAV, wind map at t = 600 s (cf. Fig. 6)"
"${py[@]}" profile "$runs/paper_single_uav.h5" results/fig7_vertical_profile.png

step "Table III sweep (1 to 5 UAVs, ten runs each; Fig. 8)"
rm -rf "$sweep"  # a clean sweep, so the measured wall time is the whole sweep's
sweep_start=$(date +%s.%N)
"$soarsim" sweep scenarios/paper_table3.yaml --jobs "$jobs" --out "$sweep"
sweep_s=$(awk -v a="$sweep_start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
"${py[@]}" table3 "$sweep" results/table3.md
cp "$sweep/summary.csv" results/table3_runs.csv.tmp && mv results/table3_runs.csv.tmp results/table3_runs.csv
"$soarsim" field scenarios/paper_table3.yaml --time 450 --out "$runs/paper_table3_field_t450.h5"
"${py[@]}" trajectory "$sweep/uavs3_run0000.h5" "$runs/paper_table3_field_t450.h5" \
  results/fig8_three_uavs.png --title "Three UAVs (run 0), wind map at t = 450 s (cf. Fig. 8)"

step "calibration of the open values against Table III (288 grid points, then a local search in half steps; results/calibration.md, sensitivity.md)"
"$root/scripts/calibrate.sh" --jobs "$jobs"

step "wind, turbulence and thermal models (Table III's scenario swept; results/wind.md)"
"$root/scripts/wind-results.sh" --jobs "$jobs"

step "La Cartuja (two UAVs; KML)"
"$soarsim" run scenarios/la_cartuja.yaml --out "$runs/la_cartuja.h5"
"${py[@]}" kml "$runs/la_cartuja.h5" results/la_cartuja.kml

step "detection quality (200 seeded passes, both estimators)"
"$soarsim" bench-detect --passes 200 --seed 1 --out results/detection_quality.md >/dev/null

step "real flights (every IGC file in tests/data/igc; one drawn, its day as a scenario)"
"$soarsim" real-flights tests/data/igc/*.igc --out results/real_flights.md >/dev/null
"$soarsim" igc tests/data/igc/olsztyn.igc --out "$runs/olsztyn_flight.h5" \
  --scenario "$runs/olsztyn_day.yaml" >/dev/null
"${py[@]}" flight "$runs/olsztyn_flight.h5" results/real_flight_olsztyn.png \
  --title "olsztyn.igc: circling climbs and Algorithm 1's total-energy detections"
"$soarsim" run "$runs/olsztyn_day.yaml" --out "$runs/olsztyn_day.h5" >/dev/null

step "the Python module's example: a hand-written policy against the built-in planner (results/python_policy.md)"
PYTHONPATH="$root/build/python" /usr/bin/python3 examples/thermal_policy.py --seeds 10 > results/python_policy.md.tmp
mv results/python_policy.md.tmp results/python_policy.md

step "the replay page of the single-UAV run and its screenshot (soarsim view; headless Chromium; results/viewer.png)"
"$soarsim" view "$runs/paper_single_uav.h5" --out "$runs/paper_single_uav.html" >/dev/null
profile=$(mktemp -d)
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --hide-scrollbars --force-device-scale-factor=1 \
  --user-data-dir="$profile" --virtual-time-budget=10000 --window-size=1200,1000 \
  --screenshot="$PWD/results/viewer.png.tmp.png" "file://$PWD/$runs/paper_single_uav.html#t=600" 2>/dev/null
rm -rf "$profile"
mv results/viewer.png.tmp.png results/viewer.png

step "deconfliction benchmark (180 conflict cases, every planner; OMPL logs)"
"$root/scripts/bench-rrt-results.sh"

step "stress missions (10,000 random crowded missions; results/stress.md)"
"$soarsim" stress --missions 10000 --seed 1 --jobs "$jobs" --out results/sweeps/stress >/dev/null
cp results/sweeps/stress/stress.md results/stress.md

total_s=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { print b - a }')
cat > results/REPRODUCE.md.tmp <<MD
# How results/ was made

    scripts/reproduce.sh

Last run $(date -u +%Y-%m-%d) at commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)
on $(nproc) cores: $(printf '%.1f' "$total_s") s in all (build excluded), of which the
Table III sweep (50 missions, --jobs $jobs) took $(printf '%.2f' "$sweep_s") s wall.

| file | what | from |
|---|---|---|
| table2.md | detection and identification times (paper Table II) | results/runs/paper_single_uav.h5 |
| fig6_single_uav.png | single-UAV trajectory over the wind map at t = 600 s (Fig. 6) | same run, \`soarsim field --time 600\` |
| fig7_vertical_profile.png | altitude over time, detections and identifications (Fig. 7) | same run |
| table3.md | mission time and thermals detected per UAV count (Table III) | results/sweeps/table3/ |
| table3_runs.csv | every run of that sweep (its summary.csv) | same sweep |
| fig8_three_uavs.png | three-UAV trajectories, run 0 (Fig. 8) | results/sweeps/table3/uavs3_run0000.h5 |
| la_cartuja.kml | the La Cartuja flight for Google Earth (Fig. 10) | results/runs/la_cartuja.h5 |
| detection_quality.md | detection rate and estimate errors over seeded passes, both estimators; swath and false detections with the altimeter model off and on | \`soarsim bench-detect --passes 200 --seed 1\` |
| calibration.md | the open values calibrated against Table III: grid, criterion, best points, residual per UAV count, Table II held out | \`scripts/calibrate.sh\` (a 288-point \`soarsim sweep --set\` grid, then a local search in half steps around its best) |
| wind.md | Table III's scenario at wind 0, 3 and 6 m/s, with thermals held still, in turbulence, and with each thermal model: mission time, completion, thermals detected, wind-estimate error, losses of separation, land-outs | \`scripts/wind-results.sh\` (four \`soarsim sweep --set\` sweeps, \`soarsim table\`) |
| sensitivity.md | how each headline result moves per unit change of each open value around the calibrated point | the same sweep |
| real_flights.md | every real flight: climbs, Algorithm 1's recall (plain, total energy), unconfirmed detections, centre scatter, wind | \`soarsim real-flights tests/data/igc/*.igc\` |
| real_flight_olsztyn.png | one real flight: track, climbs, detections, vertical profile | \`soarsim igc tests/data/igc/olsztyn.igc --out\` |
| bench_rrt.md | deconfliction planners on the conflict cases, by class and overall, and the anytime curve (README's table is copied from it) | \`soarsim bench-rrt --ompl-log results/bench_rrt.log\`, scripts/bench-rrt-results.sh |
| stress.md | 10,000 random crowded missions: losses of separation, closest approaches, excursions out of the area, land-outs, deconfliction failures and fallbacks | \`soarsim stress --missions 10000 --seed 1 --out results/sweeps/stress\` |
| viewer.png | the replay page of the single-UAV run at t = 600 s, in headless Chromium | \`soarsim view results/runs/paper_single_uav.h5\`, \`chromium --screenshot\` |
| python_policy.md | a hand-written policy flown through \`soarsim.Simulation\` against the built-in planner, ten seeds | \`examples/thermal_policy.py --seeds 10\` |
| bench_rrt_<class>.log | the same run as OMPL benchmark logs, one per case class (\`ompl_benchmark_statistics.py\` loads them for Planner Arena) | same run |

Every number comes from seeded runs: the same commit gives the same tables and
figures, byte for byte, except the wall_s column of table3_runs.csv, the
wall-clock times of bench_rrt.md and its logs, and the times above.
MD
mv results/REPRODUCE.md.tmp results/REPRODUCE.md
step "done in $(printf '%.1f' "$total_s") s"
