# converging (case 46, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2150.747765, y_m: 1994.569786, z_m: 421.2388401, heading_rad: 3.791464549, goal_x_m: 849.2522347, goal_y_m: 1005.430214}
  - {id: 1, x_m: 746.3161187, y_m: 1816.279203, z_m: 415.7276693, heading_rad: 5.885859651, goal_x_m: 2253.683881, goal_y_m: 1183.720797}
  - {id: 2, x_m: 1602.936116, y_m: 689.1510108, z_m: 422.9622158, heading_rad: 7.980254754, goal_x_m: 1397.063884, goal_y_m: 2310.848989}
planner: {seed: 47}
