# committed-traffic (case 149, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 1312.494214, y_m: 2482.263498, z_m: 424.2713722, heading_rad: -1.38217405, goal_x_m: 1687.505786, goal_y_m: 517.7365017}
  - {id: 1, x_m: 743.0877504, y_m: 846.4834765, z_m: 427.4176019, heading_rad: 0.7122210526, goal_x_m: 2256.91225, goal_y_m: 2153.516523}
traffic:
  - {id: 100, x_m: 565.8513836, y_m: 1828.199858, z_m: 432.7338113, heading_rad: -0.3629946881, goal_x_m: 2513.89772, goal_y_m: 1088.281808}
  - {id: 101, x_m: 716.9698602, y_m: 1953.083018, z_m: 417.21593, heading_rad: -0.5253211043, goal_x_m: 2394.128197, goal_y_m: 980.919872}
planner: {seed: 150}
