# low-altitude (case 152, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1541.05133, y_m: 1102.112091, z_m: 150.6200267, heading_rad: 1.673605667, goal_x_m: 1475.179718, goal_y_m: 1740.569315}
  - {id: 1, x_m: 1642.633508, y_m: 1126.294658, z_m: 151.9658776, heading_rad: 1.935405055, goal_x_m: 1410.758897, goal_y_m: 1733.815162}
planner: {seed: 153}
