# near-miss (case 98, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 683.6780772, y_m: 2077.597194, z_m: 589.3897135, heading_rad: -0.6157821607, goal_x_m: 2316.321923, goal_y_m: 922.4028062}
  - {id: 1, x_m: 468.5387013, y_m: 1589.819429, z_m: 589.3897135, heading_rad: -0.08686067645, goal_x_m: 2460.998667, goal_y_m: 1416.316442}
planner: {seed: 99}
