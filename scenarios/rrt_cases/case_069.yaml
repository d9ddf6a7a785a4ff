# altitude-offset (case 69, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 2471.866226, y_m: 1264.46648, z_m: 435.0780175, heading_rad: 2.903825158, goal_x_m: 528.1337741, goal_y_m: 1735.53352}
  - {id: 1, x_m: 1580.142826, y_m: 2496.78339, z_m: 456.8234134, heading_rad: 4.632160115, goal_x_m: 1419.857174, goal_y_m: 503.2166095}
planner: {seed: 70}
