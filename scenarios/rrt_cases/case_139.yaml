# committed-traffic (case 139, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 1832.065465, y_m: 556.7436578, z_m: 288.380226, heading_rad: 1.909288778, goal_x_m: 1167.934535, goal_y_m: 2443.256342}
  - {id: 1, x_m: 1423.382097, y_m: 2497.060528, z_m: 292.3775091, heading_rad: 4.789082043, goal_x_m: 1576.617903, goal_y_m: 502.9394717}
traffic:
  - {id: 100, x_m: 835.0554213, y_m: 793.3753401, z_m: 278.7261217, heading_rad: 0.703342508, goal_x_m: 2346.440355, goal_y_m: 2075.057548}
  - {id: 101, x_m: 2577.233495, y_m: 1332.886248, z_m: 290.7077968, heading_rad: 3.032579057, goal_x_m: 456.7190421, goal_y_m: 1564.971248}
planner: {seed: 140}
