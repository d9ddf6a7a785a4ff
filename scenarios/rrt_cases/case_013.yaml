# crossing (case 13, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 2439.114057, y_m: 1843.605569, z_m: 373.4750729, heading_rad: -2.790839109, goal_x_m: 560.8859427, goal_y_m: 1156.394431}
  - {id: 1, x_m: 2318.182856, y_m: 2074.958097, z_m: 364.7002345, heading_rad: -2.529039721, goal_x_m: 681.8171436, goal_y_m: 925.0419029}
planner: {seed: 14}
