# The default scenario: the paper's Table I set-up on a 2 km x 2 km area with a
# generated wind map (12 thermals at the start, births during the mission).
simulation:
  dt_s: 0.1
  duration_limit_s: 3600
  seed: 1
environment:
  width_m: 2000          # not in the paper: 2 km x 2 km fits its mission times
  height_m: 2000
  cell_size_m: 10        # Table I
uavs:
  count: 3
  z_m: 800               # not in the paper
pois:
  count: 20
thermals:
  model: paper           # Allen's radial shape times the peak
  decay: linear          # the authors' simulator
  count: 12              # thermals at the start (paper §VI-A)
  lifetime_s: 1500       # Table I: 25 min
  drift_speed_mps: 0.5   # Table I; a random direction per thermal
  peak_mps: 3.0          # Table I: "windspeed" of the thermals
  radius_m: 80           # the authors' value
  max_altitude_m: [1000, 1500]
  noise_std_mps: 0.3     # Table I
  noise_period_s: 10
  birth_probability: 0.0035   # per second: about 5 births in the paper's 24 minutes
  min_separation_m: 300
