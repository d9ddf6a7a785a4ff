# committed-traffic (case 154, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 2295.755728, y_m: 2105.617719, z_m: 456.8190304, heading_rad: -2.491050748, goal_x_m: 704.244272, goal_y_m: 894.3822812}
  - {id: 1, x_m: 509.0793328, y_m: 1634.447876, z_m: 455.0758048, heading_rad: -0.1348562582, goal_x_m: 2490.920667, goal_y_m: 1365.552124}
traffic:
  - {id: 100, x_m: 943.651543, y_m: 2390.504354, z_m: 458.0472974, heading_rad: -0.9897540169, goal_x_m: 2017.398846, goal_y_m: 755.3375442}
  - {id: 101, x_m: 1309.618425, y_m: 2386.254731, z_m: 463.4833988, heading_rad: -1.31068825, goal_x_m: 1826.869302, goal_y_m: 442.7055314}
planner: {seed: 155}
