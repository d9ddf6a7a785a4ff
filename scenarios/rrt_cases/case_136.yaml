# shared-thermal (case 136, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 657.3119034, y_m: 1180.508937, z_m: 357.8183559, heading_rad: 0.3623893939, goal_x_m: 1555.809498, goal_y_m: 1515.842988}
  - {id: 1, x_m: 2198.031425, y_m: 929.9562323, z_m: 363.75005, heading_rad: 2.456784496, goal_x_m: 1421.618144, goal_y_m: 1551.337931}
  - {id: 2, x_m: 1644.656672, y_m: 2389.534831, z_m: 370.4157206, heading_rad: 4.551179599, goal_x_m: 1483.61058, goal_y_m: 1416.61487}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 137}
