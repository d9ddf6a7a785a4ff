# low-altitude (case 172, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1476.526539, y_m: 1899.310652, z_m: 144.6674096, heading_rad: -1.512078941, goal_x_m: 1512.006836, goal_y_m: 1295.749858}
  - {id: 1, x_m: 1419.32442, y_m: 1108.22015, z_m: 149.3342974, heading_rad: 1.367714325, goal_x_m: 1547.155266, goal_y_m: 1728.997216}
planner: {seed: 173}
