# low-altitude (case 122, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1330.044311, y_m: 1862.098141, z_m: 147.3268407, heading_rad: -1.131956818, goal_x_m: 1594.003314, goal_y_m: 1299.721766}
  - {id: 1, x_m: 1194.227823, y_m: 1242.117516, z_m: 146.1135642, heading_rad: 0.7006388964, goal_x_m: 1663.321224, goal_y_m: 1637.742038}
planner: {seed: 123}
