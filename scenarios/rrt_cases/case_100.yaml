# converging (case 100, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 938.8251879, y_m: 2260.71949, z_m: 349.2813839, heading_rad: 5.34796473, goal_x_m: 2061.174812, goal_y_m: 739.2805101}
  - {id: 1, x_m: 603.1002183, y_m: 1201.366289, z_m: 345.4523689, heading_rad: 6.604601791, goal_x_m: 2396.899782, goal_y_m: 1798.633711}
  - {id: 2, x_m: 1506.860262, y_m: 554.7147262, z_m: 349.2181436, heading_rad: 7.861238853, goal_x_m: 1493.139738, goal_y_m: 2445.285274}
  - {id: 3, x_m: 2401.139657, y_m: 1214.415283, z_m: 347.734057, heading_rad: 9.117875914, goal_x_m: 598.8603429, goal_y_m: 1785.584717}
  - {id: 4, x_m: 2050.074674, y_m: 2268.784212, z_m: 338.5661823, heading_rad: 10.37451298, goal_x_m: 949.9253258, goal_y_m: 731.2157878}
planner: {seed: 101}
