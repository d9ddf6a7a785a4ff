# The default scenario: the paper's Table I set-up on a 2 km x 2 km area.
simulation:
  dt_s: 0.1
  duration_limit_s: 3600
  seed: 1
environment:
  width_m: 2000
  height_m: 2000
  cell_size_m: 10
uavs:
  count: 3
  z_m: 800
pois:
  count: 20
