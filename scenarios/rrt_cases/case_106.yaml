# converging (case 106, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2321.027141, y_m: 965.170432, z_m: 330.3019798, heading_rad: 2.564223201, goal_x_m: 678.9728588, goal_y_m: 2034.829568}
  - {id: 1, x_m: 2262.364485, y_m: 2115.571787, z_m: 344.6217835, heading_rad: 3.820860262, goal_x_m: 737.6355148, goal_y_m: 884.4282129}
  - {id: 2, x_m: 1150.140023, y_m: 2415.273855, z_m: 345.8609556, heading_rad: 5.077497324, goal_x_m: 1849.859977, goal_y_m: 584.7261451}
  - {id: 3, x_m: 521.4101574, y_m: 1450.098564, z_m: 347.7590492, heading_rad: 6.334134385, goal_x_m: 2478.589843, goal_y_m: 1549.901436}
  - {id: 4, x_m: 1245.058194, y_m: 553.8853617, z_m: 341.2058992, heading_rad: 7.590771446, goal_x_m: 1754.941806, goal_y_m: 2446.114638}
planner: {seed: 107}
