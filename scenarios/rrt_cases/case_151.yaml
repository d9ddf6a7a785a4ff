# shared-thermal (case 151, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 1705.721662, y_m: 2458.468521, z_m: 324.567489, heading_rad: 4.500960951, goal_x_m: 1470.721523, goal_y_m: 1406.656383}
  - {id: 1, x_m: 541.5314788, y_m: 1705.721662, z_m: 327.1492918, heading_rad: 6.071757278, goal_x_m: 1556.860429, goal_y_m: 1483.8044}
  - {id: 2, x_m: 1294.278338, y_m: 541.5314788, z_m: 324.4584883, heading_rad: 7.642553605, goal_x_m: 1510.420881, goal_y_m: 1589.812572}
  - {id: 3, x_m: 2458.468521, y_m: 1294.278338, z_m: 321.2507235, heading_rad: 9.213349932, goal_x_m: 1419.467151, goal_y_m: 1510.668786}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 152}
