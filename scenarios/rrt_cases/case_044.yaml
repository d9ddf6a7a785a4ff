# near-miss (case 44, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 569.743214, y_m: 1866.909133, z_m: 354.8004756, heading_rad: -0.3756842395, goal_x_m: 2430.256786, goal_y_m: 1133.090867}
  - {id: 1, x_m: 1519.263727, y_m: 476.328889, z_m: 354.8004756, heading_rad: 1.589612384, goal_x_m: 1481.633834, goal_y_m: 2475.974855}
planner: {seed: 45}
