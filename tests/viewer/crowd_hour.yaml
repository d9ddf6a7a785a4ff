# The replay page's size and speed case (issue 17): 50 UAVs over an hour. A
# 28 km square with 8000 PoIs keeps them busy for the hour (nearest-first, the
# baseline planner, keeps it quick to run), and an open-class glider's 1:80
# glide (descent 0.0125 rad) keeps them up without climbs.
simulation: {dt_s: 0.1, duration_limit_s: 3600, seed: 2}
environment: {width_m: 28000, height_m: 28000, cell_size_m: 50}
uavs: {count: 50, z_m: 900, min_spacing_m: 300, descent_angle_rad: 0.0125}
pois: {count: 8000}
planner: {kind: nearest_first}
thermals: {count: 300, radius_m: 120, max_altitude_m: [1400, 1800], min_separation_m: 300}
