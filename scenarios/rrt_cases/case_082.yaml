# converging (case 82, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 797.6417761, y_m: 1013.54404, z_m: 397.5572653, heading_rad: 0.6057447908, goal_x_m: 2202.358224, goal_y_m: 1986.45596}
  - {id: 1, x_m: 1986.45596, y_m: 797.6417761, z_m: 395.4545224, heading_rad: 2.176541118, goal_x_m: 1013.54404, goal_y_m: 2202.358224}
  - {id: 2, x_m: 2202.358224, y_m: 1986.45596, z_m: 395.7910494, heading_rad: 3.747337444, goal_x_m: 797.6417761, goal_y_m: 1013.54404}
  - {id: 3, x_m: 1013.54404, y_m: 2202.358224, z_m: 393.1676991, heading_rad: 5.318133771, goal_x_m: 1986.45596, goal_y_m: 797.6417761}
planner: {seed: 83}
