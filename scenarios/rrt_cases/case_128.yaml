# area-edge (case 128, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 1500, y_m: 500, z_m: 427.5893895, heading_rad: 1.570796327, goal_x_m: 1500, goal_y_m: 2500}
  - {id: 1, x_m: 994.2152387, y_m: 2362.65971, z_m: 425.174193, heading_rad: -1.040504904, goal_x_m: 1587.062346, goal_y_m: 1351.50763}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 1607.062346, y_max_m: 3000}
planner: {seed: 129}
