# near-miss (case 110, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2476.220708, y_m: 1283.221011, z_m: 536.5116173, heading_rad: 2.923078869, goal_x_m: 523.7792923, goal_y_m: 1716.778989}
  - {id: 1, x_m: 714.4886294, y_m: 2156.737804, z_m: 536.5116173, heading_rad: 5.586837633, goal_x_m: 2248.868577, goal_y_m: 873.8979172}
planner: {seed: 111}
