# stress mission 3947 of seed 1 (soarsim stress; sim/experiments/stress.hpp)
simulation: {dt_s: 0.1, duration_limit_s: 1800, seed: 277565061729934992}
environment: {width_m: 1448, height_m: 1448, cell_size_m: 10}
uavs:
  list:
    - {x_m: 186.9285722, y_m: 1038.186545, z_m: 326, heading_rad: -1.937222905}
    - {x_m: 1029.312261, y_m: 320.3994011, z_m: 428, heading_rad: -0.7980815792}
    - {x_m: 1187.780071, y_m: 353.4722475, z_m: 259, heading_rad: 0.123656339}
pois:
  list:
    - {x_m: 883.5743177, y_m: 919.0826364}
    - {x_m: 635.394616, y_m: 563.7268693}
    - {x_m: 451.1514778, y_m: 909.5229588}
    - {x_m: 899.0864609, y_m: 637.5973447}
    - {x_m: 1382.061718, y_m: 1022.33232}
    - {x_m: 724.8539215, y_m: 629.352185}
    - {x_m: 613.7945996, y_m: 269.8210174}
thermals:
  model: paper
  count: 2
  min_separation_m: 300
  list:
    - {x_m: 724, y_m: 724, peak_mps: 3.2, radius_m: 140, max_altitude_m: 1254, lifetime_s: 3600}
