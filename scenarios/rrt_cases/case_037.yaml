# crossing (case 37, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1464.651777, y_m: 500.6249437, z_m: 594.1885724, heading_rad: 1.535440739, goal_x_m: 1535.348223, goal_y_m: 2499.375056}
  - {id: 1, x_m: 2474.47097, y_m: 1724.513536, z_m: 593.6234475, heading_rad: 3.368036453, goal_x_m: 525.5290297, goal_y_m: 1275.486464}
planner: {seed: 38}
