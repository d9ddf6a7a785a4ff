# area-edge (case 173, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 2500, y_m: 1500, z_m: 420.280625, heading_rad: 3.141592654, goal_x_m: 500, goal_y_m: 1500}
  - {id: 1, x_m: 2265.300756, y_m: 856.3271386, z_m: 423.0807382, heading_rad: 2.442304778, goal_x_m: 1408.240643, goal_y_m: 1577.176205}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1597.176205}
planner: {seed: 174}
