# converging-many (case 165, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 1766.82207, y_m: 2305.046912, z_m: 355.072298, heading_rad: 4.39234639, goal_x_m: 1233.17793, goal_y_m: 694.953088}
  - {id: 1, x_m: 1036.949819, y_m: 2210.548434, z_m: 364.6608953, heading_rad: 5.289944291, goal_x_m: 1963.050181, goal_y_m: 789.4515657}
  - {id: 2, x_m: 655.7637986, y_m: 1580.992493, z_m: 366.5130839, heading_rad: 6.187542192, goal_x_m: 2344.236201, goal_y_m: 1419.007507}
  - {id: 3, x_m: 910.3048572, y_m: 890.4475526, z_m: 365.9647631, heading_rad: 7.085140093, goal_x_m: 2089.695143, goal_y_m: 2109.552447}
  - {id: 4, x_m: 1608.898386, y_m: 658.9080376, z_m: 350.4079335, heading_rad: 7.982737994, goal_x_m: 1391.101614, goal_y_m: 2341.091962}
  - {id: 5, x_m: 2225.489209, y_m: 1060.727925, z_m: 349.2924716, heading_rad: 8.880335896, goal_x_m: 774.5107911, goal_y_m: 1939.272075}
  - {id: 6, x_m: 2295.77186, y_m: 1793.328645, z_m: 355.2903386, heading_rad: 9.777933797, goal_x_m: 704.2281397, goal_y_m: 1206.671355}
planner: {seed: 166}
