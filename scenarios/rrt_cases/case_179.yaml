# committed-traffic (case 179, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 2387.98583, y_m: 1040.129187, z_m: 556.1850155, heading_rad: 2.663742943, goal_x_m: 612.0141695, goal_y_m: 1959.870813}
  - {id: 1, x_m: 2174.02874, y_m: 2238.705122, z_m: 550.517076, heading_rad: 3.972739882, goal_x_m: 825.97126, goal_y_m: 761.2948777}
traffic:
  - {id: 100, x_m: 1745.946269, y_m: 2641.638409, z_m: 557.5882864, heading_rad: -1.717583741, goal_x_m: 1434.002158, goal_y_m: 531.7814582}
  - {id: 101, x_m: 2297.623911, y_m: 1793.940317, z_m: 565.967132, heading_rad: -2.891394722, goal_x_m: 451.6626876, goal_y_m: 1322.199817}
  - {id: 102, x_m: 1378.107219, y_m: 2452.082438, z_m: 563.1385273, heading_rad: -1.393263027, goal_x_m: 1717.145999, goal_y_m: 562.4689188}
planner: {seed: 180}
