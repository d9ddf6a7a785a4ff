# low-altitude (case 157, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1749.396991, y_m: 1187.268261, z_m: 123.8578195, heading_rad: 2.243998175, goal_x_m: 1453.609681, goal_y_m: 1558.171212}
  - {id: 1, x_m: 1812.731739, y_m: 1749.396991, z_m: 128.0045751, heading_rad: 3.814794502, goal_x_m: 1421.544313, goal_y_m: 1437.433238}
planner: {seed: 158}
