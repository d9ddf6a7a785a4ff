# head-on (case 108, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2475.682474, y_m: 1280.811245, z_m: 361.515727, heading_rad: 2.920609725, goal_x_m: 524.3175262, goal_y_m: 1719.188755}
  - {id: 1, x_m: 522.790128, y_m: 1712.389795, z_m: 359.2704672, heading_rad: 6.062202378, goal_x_m: 2474.155076, goal_y_m: 1274.012285}
planner: {seed: 109}
