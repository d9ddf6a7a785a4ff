# near-miss (case 32, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 1739.671533, y_m: 2470.854035, z_m: 366.6971736, heading_rad: -1.812823836, goal_x_m: 1260.328467, goal_y_m: 529.1459655}
  - {id: 1, x_m: 565.5673564, y_m: 1953.364161, z_m: 366.6971736, heading_rad: -0.4517181213, goal_x_m: 2364.964257, goal_y_m: 1080.340223}
planner: {seed: 33}
