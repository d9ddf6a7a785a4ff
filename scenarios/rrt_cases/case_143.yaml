# area-edge (case 143, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 1500, y_m: 2500, z_m: 450.0472864, heading_rad: -1.570796327, goal_x_m: 1500, goal_y_m: 500}
  - {id: 1, x_m: 812.3420049, y_m: 2226.034766, z_m: 440.3040671, heading_rad: -0.81253797, goal_x_m: 1578.214971, goal_y_m: 1417.420013}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 1598.214971, y_max_m: 3000}
planner: {seed: 144}
