# near-miss (case 38, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2401.23384, y_m: 1066.666912, z_m: 285.4658706, heading_rad: 2.693404789, goal_x_m: 598.7661599, goal_y_m: 1933.333088}
  - {id: 1, x_m: 2457.596817, y_m: 1891.035945, z_m: 285.4658706, heading_rad: 3.529277667, goal_x_m: 606.0233932, goal_y_m: 1134.943453}
planner: {seed: 39}
