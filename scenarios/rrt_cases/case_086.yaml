# near-miss (case 86, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 529.7993537, y_m: 1742.302922, z_m: 298.453737, heading_rad: -0.2447388053, goal_x_m: 2470.200646, goal_y_m: 1257.697078}
  - {id: 1, x_m: 1272.065151, y_m: 484.4690635, z_m: 298.453737, heading_rad: 1.350006447, goal_x_m: 1710.065944, goal_y_m: 2435.918603}
planner: {seed: 87}
