# altitude-offset (case 111, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1778.262294, y_m: 539.4948746, z_m: 585.827638, heading_rad: 1.852780802, goal_x_m: 1221.737706, goal_y_m: 2460.505125}
  - {id: 1, x_m: 2499.8086, y_m: 1480.435656, z_m: 596.7436445, heading_rad: 3.122027061, goal_x_m: 500.1914001, goal_y_m: 1519.564344}
planner: {seed: 112}
