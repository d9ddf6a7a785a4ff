# converging (case 64, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1307.582284, y_m: 640.7055008, z_m: 527.8056478, heading_rad: 1.350505103, goal_x_m: 1692.417716, goal_y_m: 2359.294499}
  - {id: 1, x_m: 2340.379724, y_m: 1763.008619, z_m: 520.6343437, heading_rad: 3.444900206, goal_x_m: 659.6202762, goal_y_m: 1236.991381}
  - {id: 2, x_m: 852.0379925, y_m: 2096.28588, z_m: 523.1992207, heading_rad: 5.539295308, goal_x_m: 2147.962007, goal_y_m: 903.7141199}
planner: {seed: 65}
