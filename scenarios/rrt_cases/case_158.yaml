# area-edge (case 158, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 500, y_m: 1500, z_m: 485.9788123, heading_rad: 0, goal_x_m: 2500, goal_y_m: 1500}
  - {id: 1, x_m: 865.7167078, y_m: 726.8992917, z_m: 494.5795389, heading_rad: 0.8837152159, goal_x_m: 1579.672212, goal_y_m: 1597.109043}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1617.109043}
planner: {seed: 159}
