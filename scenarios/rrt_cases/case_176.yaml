# shared-thermal (case 176, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 2063.815527, y_m: 909.3502302, z_m: 316.020425, heading_rad: 2.332954803, goal_x_m: 1463.762897, goal_y_m: 1541.545532}
  - {id: 1, x_m: 2090.64977, y_m: 2063.815527, z_m: 312.9347509, heading_rad: 3.90375113, goal_x_m: 1432.313804, goal_y_m: 1444.610531}
  - {id: 2, x_m: 936.1844732, y_m: 2090.64977, z_m: 315.8707181, heading_rad: 5.474547457, goal_x_m: 1556.018886, goal_y_m: 1446.086518}
  - {id: 3, x_m: 909.3502302, y_m: 936.1844732, z_m: 313.3447025, heading_rad: 7.045343784, goal_x_m: 1567.691219, goal_y_m: 1558.08441}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 177}
