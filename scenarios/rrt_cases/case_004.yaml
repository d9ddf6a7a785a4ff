# converging (case 4, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2375.774034, y_m: 1474.597253, z_m: 311.2120359, heading_rad: 3.112594732, goal_x_m: 624.2259659, goal_y_m: 1525.402747}
  - {id: 1, x_m: 1084.112408, y_m: 2271.143935, z_m: 308.0301875, heading_rad: 5.206989834, goal_x_m: 1915.887592, goal_y_m: 728.8560648}
  - {id: 2, x_m: 1040.113558, y_m: 754.2588122, z_m: 309.3944733, heading_rad: 7.301384937, goal_x_m: 1959.886442, goal_y_m: 2245.741188}
planner: {seed: 5}
