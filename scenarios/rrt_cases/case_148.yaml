# area-edge (case 148, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 2500, y_m: 1500, z_m: 430.2121299, heading_rad: 3.141592654, goal_x_m: 500, goal_y_m: 1500}
  - {id: 1, x_m: 1879.587546, y_m: 574.8441779, z_m: 432.981106, heading_rad: 1.960146761, goal_x_m: 1476.305552, goal_y_m: 1557.749672}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1577.749672}
planner: {seed: 149}
