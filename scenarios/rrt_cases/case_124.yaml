# committed-traffic (case 124, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 1399.333319, y_m: 505.0797925, z_m: 300.7571457, heading_rad: 1.469958843, goal_x_m: 1600.666681, goal_y_m: 2494.920207}
  - {id: 1, x_m: 2434.964669, y_m: 1145.259154, z_m: 292.4460164, heading_rad: 2.778955782, goal_x_m: 565.0353309, goal_y_m: 1854.740846}
traffic:
  - {id: 100, x_m: 2527.928417, y_m: 1759.495898, z_m: 293.2439108, heading_rad: -2.868658911, goal_x_m: 606.1556844, goal_y_m: 1221.554882}
  - {id: 101, x_m: 574.914388, y_m: 1150.742666, z_m: 302.5071113, heading_rad: 0.3852575397, goal_x_m: 2453.636017, goal_y_m: 1912.605402}
planner: {seed: 125}
