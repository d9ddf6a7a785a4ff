# near-thermal (case 71, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 538.425329, y_m: 1774.543534, z_m: 458.3903352, heading_rad: -0.2781149635, goal_x_m: 2461.574671, goal_y_m: 1225.456466}
  - {id: 1, x_m: 1320.684272, y_m: 516.2084216, z_m: 458.3903352, heading_rad: 1.390505465, goal_x_m: 1679.315728, goal_y_m: 2483.791578}
thermals:
  - {x_m: 1346.245687, y_m: 1564.946765, peak_mps: 3, radius_m: 80}
planner: {seed: 72}
