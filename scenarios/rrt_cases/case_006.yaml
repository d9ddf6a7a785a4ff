# head-on (case 6, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 523.658551, y_m: 1716.234537, z_m: 301.134377, heading_rad: -0.2179561052, goal_x_m: 2476.341449, goal_y_m: 1283.765463}
  - {id: 1, x_m: 2478.360867, y_m: 1292.883535, z_m: 305.4881255, heading_rad: 2.923636548, goal_x_m: 525.6779695, goal_y_m: 1725.352608}
planner: {seed: 7}
