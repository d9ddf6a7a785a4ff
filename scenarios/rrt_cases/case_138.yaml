# area-edge (case 138, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 2500, y_m: 1500, z_m: 435.2236921, heading_rad: 3.141592654, goal_x_m: 500, goal_y_m: 1500}
  - {id: 1, x_m: 1322.965823, y_m: 515.7952956, z_m: 435.6667622, heading_rad: 1.392824118, goal_x_m: 1510.49151, goal_y_m: 1558.326556}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1578.326556}
planner: {seed: 139}
