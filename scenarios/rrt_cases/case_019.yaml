# crossing (case 19, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1960.117251, y_m: 2387.858162, z_m: 485.8714063, heading_rad: -2.048923582, goal_x_m: 1039.882749, goal_y_m: 612.1418385}
  - {id: 1, x_m: 761.4819793, y_m: 2174.233738, z_m: 484.3132482, heading_rad: -0.7399266427, goal_x_m: 2238.518021, goal_y_m: 825.7662622}
planner: {seed: 20}
