# The golden scenario: a short seeded mission that exercises every block (thermal
# detection and identification, climbs, assignment between three UAVs, conflict
# prediction and deconfliction) in well under a second. Its summary and the digest
# of its run file are tests/golden/short_mission.summary.json and .digest;
# regenerate them on purpose with scripts/update-golden.sh.
simulation: {seed: 7, duration_limit_s: 1500}
environment: {width_m: 1400, height_m: 1400}
uavs: {count: 3, z_m: 350, min_spacing_m: 250}
pois: {count: 15, seed: 5}
thermals:
  count: 5
  seed: 5
  radius_m: 80
  peak_mps: 3.0
  max_altitude_m: [800, 1000]
