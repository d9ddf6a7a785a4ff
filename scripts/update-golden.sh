#!/usr/bin/env bash
# Regenerates the golden scenario outputs in tests/golden/ (the summary and the
# run file's digest of tests/golden/short_mission.yaml), on purpose, after a
# change in behaviour; then shows what changed. Commit them with the change and
# say why the outputs moved.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root"
SOARSIM_UPDATE_GOLDEN=1 build/tests/sim_tests --gtest_filter='Golden.ShortMissionMatchesItsGoldenFiles'
git --no-pager diff --stat -- tests/golden || true
