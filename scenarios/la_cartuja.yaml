# The flight experiment at the La Cartuja airfield, Seville (§VI-B, Figs. 9-10):
# two UAVs (one real, one simulated in the paper), gliding angle 0.11 rad,
# airspeed 13.89 m/s, climb 1.9 m/s in an emulated thermal, three PoIs. The real
# UAV visited PoI1 and PoI3, the simulated one PoI2; here both are simulated.
# The paper gives no positions: these put the emulated thermal on the real
# UAV's first leg, too low to reach a PoI without climbing there.
simulation:
  dt_s: 0.1
  duration_limit_s: 1800
  seed: 1
environment:
  width_m: 1500          # not given: the flying field, about 1.5 km x 1.5 km
  height_m: 1500
  cell_size_m: 10
  # The local frame's origin (the area's south-west corner), near the La Cartuja
  # airfield (approximate; the paper gives no coordinates).
  origin: {latitude_deg: 37.4083, longitude_deg: -6.0047, altitude_m: 10}
uavs:
  airspeed_mps: 13.89    # the experiment's values
  descent_angle_rad: 0.11
  climb_rate_mps: 1.9
  min_altitude_m: 60     # not given: a lower floor fits a small field
  climb_model: fixed_rate  # the thermal was emulated with the motor at 1.9 m/s
  list:                  # not given: the real UAV starts too low to reach any PoI and
                         # crosses the emulated thermal on its way north; the simulated
                         # one starts high enough to need no climb
    - {x_m: 300, y_m: 250, z_m: 170, heading_rad: 1.57}   # the real UAV
    - {x_m: 1200, y_m: 300, z_m: 280, heading_rad: 1.57}  # the simulated UAV
pois:
  list:                  # PoI1, PoI2, PoI3 as in Fig. 9 (positions not given)
    - {x_m: 300, y_m: 1350}
    - {x_m: 1200, y_m: 1350}
    - {x_m: 700, y_m: 1400}
thermals:
  noise_std_mps: 0.0     # an emulated thermal: no noise, no births
  birth_probability: 0.0
  count: 0
  list:                  # the black cylinder of Fig. 10
    - {x_m: 300, y_m: 650, peak_mps: 3.0, radius_m: 80, max_altitude_m: 600, lifetime_s: 7200}
planner:
  kind: brhs
  climb_ceiling_m: 300   # not given: a small field's ceiling
