# crossing (case 115, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 2428.70548, y_m: 1870.818193, z_m: 310.5546669, heading_rad: -2.761702784, goal_x_m: 571.2945204, goal_y_m: 1129.181807}
  - {id: 1, x_m: 506.9645816, y_m: 1382.183796, z_m: 301.3220193, heading_rad: 0.1180904816, goal_x_m: 2493.035418, goal_y_m: 1617.816204}
planner: {seed: 116}
