# low-altitude (case 132, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1706.883581, y_m: 1157.656337, z_m: 134.9935305, heading_rad: 2.114382947, goal_x_m: 1425.482363, goal_y_m: 1623.309161}
  - {id: 1, x_m: 1492.005394, y_m: 1899.9201, z_m: 134.727012, heading_rad: 4.732376825, goal_x_m: 1502.846258, goal_y_m: 1357.619502}
planner: {seed: 133}
