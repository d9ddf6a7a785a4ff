# converging (case 70, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2342.214294, y_m: 2032.734986, z_m: 533.6135017, heading_rad: 3.705596268, goal_x_m: 657.7857061, goal_y_m: 967.2650142}
  - {id: 1, x_m: 617.5308218, y_m: 1963.011481, z_m: 529.5673576, heading_rad: 5.799991371, goal_x_m: 2382.469178, goal_y_m: 1036.988519}
  - {id: 2, x_m: 1540.254884, y_m: 504.2535332, z_m: 519.0877698, heading_rad: 7.894386473, goal_x_m: 1459.745116, goal_y_m: 2495.746467}
planner: {seed: 71}
