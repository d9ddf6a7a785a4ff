# crossing (case 1, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1844.129938, y_m: 2438.922034, z_m: 565.790406, heading_rad: -1.922108294, goal_x_m: 1155.870062, goal_y_m: 561.0779662}
  - {id: 1, x_m: 592.7452499, y_m: 1079.418476, z_m: 567.0633766, heading_rad: 0.4340861959, goal_x_m: 2407.25475, goal_y_m: 1920.581524}
planner: {seed: 2}
