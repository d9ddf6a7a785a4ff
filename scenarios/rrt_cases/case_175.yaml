# converging-many (case 175, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 2196.154931, y_m: 1906.629706, z_m: 272.4810757, heading_rad: 3.670244941, goal_x_m: 803.8450688, goal_y_m: 1093.370294}
  - {id: 1, x_m: 1495.92581, y_m: 2306.202708, z_m: 274.4653095, heading_rad: 4.717442492, goal_x_m: 1504.07419, goal_y_m: 693.7972917}
  - {id: 2, x_m: 799.7708793, y_m: 1899.573002, z_m: 271.7477617, heading_rad: 5.764640043, goal_x_m: 2200.229121, goal_y_m: 1100.426998}
  - {id: 3, x_m: 803.8450688, y_m: 1093.370294, z_m: 280.1978811, heading_rad: 6.811837595, goal_x_m: 2196.154931, goal_y_m: 1906.629706}
  - {id: 4, x_m: 1504.07419, y_m: 693.7972917, z_m: 267.1047186, heading_rad: 7.859035146, goal_x_m: 1495.92581, goal_y_m: 2306.202708}
  - {id: 5, x_m: 2200.229121, y_m: 1100.426998, z_m: 280.3219211, heading_rad: 8.906232697, goal_x_m: 799.7708793, goal_y_m: 1899.573002}
planner: {seed: 176}
