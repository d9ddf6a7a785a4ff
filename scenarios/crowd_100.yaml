# Scale (issue 15, part 4): 100 UAVs over 10 km x 10 km with 500 PoIs, at the
# density of default.yaml (one UAV, five PoIs and three thermals per square
# kilometre). The benchmark BM_Crowd runs it and the same density at other team
# sizes; the target is at least 100 times faster than real time with no loss of
# separation.
simulation:
  dt_s: 0.1
  duration_limit_s: 3600
  seed: 1
environment:
  width_m: 10000
  height_m: 10000
  cell_size_m: 10
uavs:
  count: 100
  z_m: 800
pois:
  count: 500
thermals:
  model: paper
  decay: linear
  count: 300             # default.yaml's 12 on 4 km^2, over 100 km^2
  lifetime_s: 1500
  drift_speed_mps: 0.5
  peak_mps: 3.0
  radius_m: 80
  max_altitude_m: [1000, 1500]
  noise_std_mps: 0.3
  noise_period_s: 10
  birth_probability: 0.0875   # default.yaml's 0.0035 per 4 km^2, over 100 km^2
  min_separation_m: 300
