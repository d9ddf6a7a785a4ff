# low-altitude (case 142, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1395.840329, y_m: 1886.200418, z_m: 123.2901309, heading_rad: -1.307360705, goal_x_m: 1518.449838, goal_y_m: 1431.59219}
  - {id: 1, x_m: 1100.000535, y_m: 1499.345507, z_m: 121.9658776, heading_rad: 0.001636233673, goal_x_m: 1562.566633, goal_y_m: 1500.102374}
planner: {seed: 143}
