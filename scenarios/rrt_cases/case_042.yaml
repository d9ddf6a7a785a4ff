# head-on (case 42, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2491.202503, y_m: 1632.35406, z_m: 476.4295901, heading_rad: -3.008849094, goal_x_m: 508.7974966, goal_y_m: 1367.64594}
  - {id: 1, x_m: 510.1570108, y_m: 1357.464507, z_m: 473.7530965, heading_rad: 0.1327435591, goal_x_m: 2492.562018, goal_y_m: 1622.172627}
planner: {seed: 43}
