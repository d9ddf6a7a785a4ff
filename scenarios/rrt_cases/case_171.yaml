# shared-thermal (case 171, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 2044.515971, y_m: 2187.031912, z_m: 301.0533929, heading_rad: 4.042199365, goal_x_m: 1466.245414, goal_y_m: 1441.61159}
  - {id: 1, x_m: 632.7549257, y_m: 1628.048708, z_m: 303.6449817, heading_rad: 6.136594468, goal_x_m: 1598.180073, goal_y_m: 1497.088745}
  - {id: 2, x_m: 1822.729103, y_m: 684.9193804, z_m: 308.1150196, heading_rad: 8.23098957, goal_x_m: 1486.16375, goal_y_m: 1559.825533}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 172}
