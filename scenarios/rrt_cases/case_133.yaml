# area-edge (case 133, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 500, y_m: 1500, z_m: 391.6694007, heading_rad: 0, goal_x_m: 2500, goal_y_m: 1500}
  - {id: 1, x_m: 2221.846078, y_m: 807.9463603, z_m: 392.4056822, heading_rad: 2.377262484, goal_x_m: 1394.277525, goal_y_m: 1601.359037}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1621.359037}
planner: {seed: 134}
