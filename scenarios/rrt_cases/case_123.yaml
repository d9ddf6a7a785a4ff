# area-edge (case 123, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 2500, y_m: 1500, z_m: 510.806034, heading_rad: 3.141592654, goal_x_m: 500, goal_y_m: 1500}
  - {id: 1, x_m: 2305.363004, y_m: 907.2180578, z_m: 506.3187638, heading_rad: 2.507083915, goal_x_m: 1426.269113, goal_y_m: 1554.269116}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1574.269116}
planner: {seed: 124}
