# crossing (case 73, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1037.669306, y_m: 2386.707578, z_m: 484.3703611, heading_rad: -1.090174443, goal_x_m: 1962.330694, goal_y_m: 613.2924217}
  - {id: 1, x_m: 500.9233645, y_m: 1542.963663, z_m: 485.5062019, heading_rad: -0.04297689175, goal_x_m: 2499.076636, goal_y_m: 1457.036337}
planner: {seed: 74}
