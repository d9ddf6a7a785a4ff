# near-thermal (case 95, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 1300.325638, y_m: 2479.862311, z_m: 305.9704868, heading_rad: -1.369770747, goal_x_m: 1699.674362, goal_y_m: 520.1376888}
  - {id: 1, x_m: 541.1597279, y_m: 1216.053997, z_m: 305.9704868, heading_rad: 0.2879070076, goal_x_m: 2458.840272, goal_y_m: 1783.946003}
thermals:
  - {x_m: 1376.274048, y_m: 1593.139266, peak_mps: 3, radius_m: 80}
planner: {seed: 96}
