# area-edge (case 153, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 2500, y_m: 1500, z_m: 370.381658, heading_rad: 3.141592654, goal_x_m: 500, goal_y_m: 1500}
  - {id: 1, x_m: 1727.457234, y_m: 526.2119292, z_m: 378.8450696, heading_rad: 1.800261999, goal_x_m: 1488.746227, goal_y_m: 1548.179562}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1568.179562}
planner: {seed: 154}
