# converging (case 58, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2224.169803, y_m: 2114.149156, z_m: 279.7652019, heading_rad: 3.844967171, goal_x_m: 775.8301972, goal_y_m: 885.8508441}
  - {id: 1, x_m: 606.0463278, y_m: 1820.074868, z_m: 296.7123253, heading_rad: 5.939362273, goal_x_m: 2393.953672, goal_y_m: 1179.925132}
  - {id: 2, x_m: 1669.783869, y_m: 565.7759761, z_m: 290.3569099, heading_rad: 8.033757375, goal_x_m: 1330.216131, goal_y_m: 2434.224024}
planner: {seed: 59}
