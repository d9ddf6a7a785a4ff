# converging (case 118, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2326.304802, y_m: 1889.453712, z_m: 346.1110984, heading_rad: 3.582033897, goal_x_m: 673.6951983, goal_y_m: 1110.546288}
  - {id: 1, x_m: 1110.546288, y_m: 2326.304802, z_m: 336.901159, heading_rad: 5.152830224, goal_x_m: 1889.453712, goal_y_m: 673.6951983}
  - {id: 2, x_m: 673.6951983, y_m: 1110.546288, z_m: 342.6761457, heading_rad: 6.72362655, goal_x_m: 2326.304802, goal_y_m: 1889.453712}
  - {id: 3, x_m: 1889.453712, y_m: 673.6951983, z_m: 353.1666039, heading_rad: 8.294422877, goal_x_m: 1110.546288, goal_y_m: 2326.304802}
planner: {seed: 119}
