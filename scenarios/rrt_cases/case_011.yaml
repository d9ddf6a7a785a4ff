# near-thermal (case 11, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 502.8191672, y_m: 1575.035903, z_m: 563.8314269, heading_rad: -0.07510649556, goal_x_m: 2497.180833, goal_y_m: 1424.964097}
  - {id: 1, x_m: 1733.556996, y_m: 527.6568869, z_m: 563.8314269, heading_rad: 1.806530581, goal_x_m: 1266.443004, goal_y_m: 2472.343113}
thermals:
  - {x_m: 1306.986721, y_m: 1564.508602, peak_mps: 3, radius_m: 80}
planner: {seed: 12}
