# committed-traffic (case 159, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 595.4712326, y_m: 1073.587396, z_m: 252.1055709, heading_rad: 0.4405230136, goal_x_m: 2404.528767, goal_y_m: 1926.412604}
  - {id: 1, x_m: 1926.412604, y_m: 595.4712326, z_m: 244.630898, heading_rad: 2.01131934, goal_x_m: 1073.587396, goal_y_m: 2404.528767}
traffic:
  - {id: 100, x_m: 629.6458897, y_m: 2110.67879, z_m: 253.590165, heading_rad: -0.6037881798, goal_x_m: 2344.386964, goal_y_m: 928.0004429}
planner: {seed: 160}
