# committed-traffic (case 164, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 998.2192436, y_m: 2364.99484, z_m: 386.7135177, heading_rad: -1.045140087, goal_x_m: 2001.780756, goal_y_m: 635.0051604}
  - {id: 1, x_m: 794.3495611, y_m: 791.4398698, z_m: 385.2654523, heading_rad: 0.7874556272, goal_x_m: 2205.650439, goal_y_m: 2208.56013}
traffic:
  - {id: 100, x_m: 2419.103098, y_m: 1444.978138, z_m: 389.0035318, heading_rad: 3.007987332, goal_x_m: 531.3429234, goal_y_m: 1698.704446}
  - {id: 101, x_m: 1799.298039, y_m: 2494.60343, z_m: 385.307491, heading_rad: -1.799332998, goal_x_m: 1323.219722, goal_y_m: 447.8380535}
planner: {seed: 165}
