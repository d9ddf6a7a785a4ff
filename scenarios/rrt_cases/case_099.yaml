# altitude-offset (case 99, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 2424.127354, y_m: 1882.084589, z_m: 272.0009641, heading_rad: -2.749541668, goal_x_m: 575.8726459, goal_y_m: 1117.915411}
  - {id: 1, x_m: 1105.727984, y_m: 2418.993785, z_m: 291.3978724, heading_rad: -1.165520764, goal_x_m: 1894.272016, goal_y_m: 581.0062148}
planner: {seed: 100}
