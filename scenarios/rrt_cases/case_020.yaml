# near-miss (case 20, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 1938.141223, y_m: 601.0938489, z_m: 285.3246353, heading_rad: 2.024326135, goal_x_m: 1061.858777, goal_y_m: 2398.906151}
  - {id: 1, x_m: 2385.99021, y_m: 2017.073935, z_m: 285.3246353, heading_rad: 3.669874503, goal_x_m: 658.6414514, goal_y_m: 1008.973609}
planner: {seed: 21}
