#!/usr/bin/env bash
# The main job: builds if needed, then runs the paper's single-UAV scenario
# (scenarios/paper_single_uav.yaml), writing its
# HDF5 file under results/runs/ and printing a summary.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root"
exec ./build/soarsim run scenarios/paper_single_uav.yaml "$@"
