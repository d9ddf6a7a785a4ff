# head-on (case 102, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 1437.742677, y_m: 2498.060131, z_m: 583.4672879, heading_rad: -1.508498715, goal_x_m: 1562.257323, goal_y_m: 501.9398687}
  - {id: 1, x_m: 1568.002487, y_m: 502.2982424, z_m: 584.3650221, heading_rad: 1.633093938, goal_x_m: 1443.48784, goal_y_m: 2498.418505}
planner: {seed: 103}
