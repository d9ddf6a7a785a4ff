# committed-traffic (case 129, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 2463.152557, y_m: 1231.04433, z_m: 505.5471493, heading_rad: 2.869284069, goal_x_m: 536.8474433, goal_y_m: 1768.95567}
  - {id: 1, x_m: 639.2769206, y_m: 2009.073453, z_m: 505.5594794, heading_rad: 5.749077335, goal_x_m: 2360.723079, goal_y_m: 990.926547}
traffic:
  - {id: 100, x_m: 2549.850719, y_m: 2083.460949, z_m: 499.8233224, heading_rad: -2.663182367, goal_x_m: 686.0843684, goal_y_m: 1116.926758}
  - {id: 101, x_m: 1984.045584, y_m: 2316.991675, z_m: 509.8843918, heading_rad: -2.120529353, goal_x_m: 970.6143232, goal_y_m: 663.0525463}
  - {id: 102, x_m: 1260.945547, y_m: 338.5252836, z_m: 505.3646296, heading_rad: 1.295210319, goal_x_m: 1833.66789, goal_y_m: 2363.84373}
planner: {seed: 130}
