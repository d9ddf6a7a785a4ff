# altitude-offset (case 93, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1401.055127, y_m: 2495.092916, z_m: 278.0395548, heading_rad: -1.471689292, goal_x_m: 1598.944873, goal_y_m: 504.9070837}
  - {id: 1, x_m: 555.6787803, y_m: 1829.024975, z_m: 286.1167078, heading_rad: -0.3352708749, goal_x_m: 2444.32122, goal_y_m: 1170.975025}
planner: {seed: 94}
