# altitude-offset (case 15, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1697.538737, y_m: 2480.295082, z_m: 333.8489968, heading_rad: -1.769642872, goal_x_m: 1302.461263, goal_y_m: 519.7049181}
  - {id: 1, x_m: 514.2837725, y_m: 1331.585277, z_m: 355.7477033, heading_rad: 0.1692211982, goal_x_m: 2485.716228, goal_y_m: 1668.414723}
planner: {seed: 16}
