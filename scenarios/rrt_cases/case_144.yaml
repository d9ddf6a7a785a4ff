# committed-traffic (case 144, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 1954.889476, y_m: 2390.547901, z_m: 304.4680615, heading_rad: -2.043044429, goal_x_m: 1045.110524, goal_y_m: 609.4520987}
  - {id: 1, x_m: 956.2076323, y_m: 2339.219793, z_m: 309.3348383, heading_rad: -0.9958468781, goal_x_m: 2043.792368, goal_y_m: 660.7802071}
traffic:
  - {id: 100, x_m: 715.6849565, y_m: 1856.192541, z_m: 304.4025366, heading_rad: -0.458962555, goal_x_m: 2454.269024, goal_y_m: 997.0584861}
  - {id: 101, x_m: 634.6527233, y_m: 1284.346128, z_m: 306.529635, heading_rad: 0.3302645004, goal_x_m: 2495.537124, goal_y_m: 1922.295313}
  - {id: 102, x_m: 495.5931696, y_m: 1694.999873, z_m: 297.3266903, heading_rad: -0.1339471324, goal_x_m: 2471.572657, goal_y_m: 1428.728715}
planner: {seed: 145}
