# shared-thermal (case 131, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 2285.418845, y_m: 1964.65623, z_m: 499.7479795, heading_rad: 3.675815091, goal_x_m: 1412.755926, goal_y_m: 1453.895832}
  - {id: 1, x_m: 1035.34377, y_m: 2285.418845, z_m: 486.5488619, heading_rad: 5.246611418, goal_x_m: 1525.639869, goal_y_m: 1449.894911}
  - {id: 2, x_m: 714.5811549, y_m: 1035.34377, z_m: 499.0960091, heading_rad: 6.817407745, goal_x_m: 1588.859, goal_y_m: 1543.202362}
  - {id: 3, x_m: 1964.65623, y_m: 714.5811549, z_m: 491.7715996, heading_rad: 8.388204071, goal_x_m: 1459.468703, goal_y_m: 1555.44335}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 132}
