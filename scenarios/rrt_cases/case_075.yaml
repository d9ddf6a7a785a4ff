# altitude-offset (case 75, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1785.04002, y_m: 541.4843836, z_m: 365.413777, heading_rad: 1.859844507, goal_x_m: 1214.95998, goal_y_m: 2458.515616}
  - {id: 1, x_m: 2106.189002, y_m: 2295.320623, z_m: 380.7468242, heading_rad: 4.061128966, goal_x_m: 893.810998, goal_y_m: 704.6793767}
planner: {seed: 76}
