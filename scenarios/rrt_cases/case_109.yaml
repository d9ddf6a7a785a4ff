# crossing (case 109, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 2315.95566, y_m: 921.8855122, z_m: 366.5226954, heading_rad: 2.525176662, goal_x_m: 684.0443401, goal_y_m: 2078.114488}
  - {id: 1, x_m: 1592.684003, y_m: 2495.695574, z_m: 369.2437815, heading_rad: 4.619571764, goal_x_m: 1407.315997, goal_y_m: 504.3044262}
planner: {seed: 110}
