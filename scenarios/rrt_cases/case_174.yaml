# committed-traffic (case 174, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 2499.879211, y_m: 1515.542325, z_m: 322.5480043, heading_rad: -3.126049702, goal_x_m: 500.1207892, goal_y_m: 1484.457675}
  - {id: 1, x_m: 2196.031287, y_m: 2218.011454, z_m: 323.3373119, heading_rad: -2.340651539, goal_x_m: 803.9687134, goal_y_m: 781.988546}
traffic:
  - {id: 100, x_m: 2178.224075, y_m: 655.3463551, z_m: 312.8820524, heading_rad: 2.356177781, goal_x_m: 722.9591265, goal_y_m: 2110.659937}
  - {id: 101, x_m: 861.7285979, y_m: 2011.247105, z_m: 318.3522379, heading_rad: -0.7099693589, goal_x_m: 2316.400396, goal_y_m: 760.9924967}
  - {id: 102, x_m: 1132.35849, y_m: 2319.192848, z_m: 328.2883818, heading_rad: -1.134922553, goal_x_m: 1943.173376, goal_y_m: 578.3110426}
planner: {seed: 175}
