# near-thermal (case 5, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2478.912805, y_m: 1295.721466, z_m: 522.4096816, heading_rad: 2.93586601, goal_x_m: 521.0871947, goal_y_m: 1704.278534}
  - {id: 1, x_m: 988.8055943, y_m: 2359.465112, z_m: 522.4096816, heading_rad: 5.248962905, goal_x_m: 2011.194406, goal_y_m: 640.5348875}
thermals:
  - {x_m: 1274.267667, y_m: 1511.765779, peak_mps: 3, radius_m: 80}
planner: {seed: 6}
