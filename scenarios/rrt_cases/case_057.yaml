# altitude-offset (case 57, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 516.7247452, y_m: 1317.874292, z_m: 258.0310004, heading_rad: 0.1831478845, goal_x_m: 2483.275255, goal_y_m: 1682.125708}
  - {id: 1, x_m: 1794.868782, y_m: 544.4622448, z_m: 272.0495129, heading_rad: 1.870114518, goal_x_m: 1205.131218, goal_y_m: 2455.537755}
planner: {seed: 58}
