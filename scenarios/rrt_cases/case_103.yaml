# crossing (case 103, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1879.197798, y_m: 2425.315638, z_m: 366.7108176, heading_rad: -1.959725519, goal_x_m: 1120.802202, goal_y_m: 574.6843618}
  - {id: 1, x_m: 888.2520496, y_m: 2291.052745, z_m: 359.9622675, heading_rad: -0.9125279679, goal_x_m: 2111.74795, goal_y_m: 708.9472551}
planner: {seed: 104}
