# crossing (case 31, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1863.780498, y_m: 568.5152983, z_m: 422.0234911, heading_rad: 1.943119592, goal_x_m: 1136.219502, goal_y_m: 2431.484702}
  - {id: 1, x_m: 2488.579664, y_m: 1349.300801, z_m: 420.7017997, heading_rad: 2.990317143, goal_x_m: 511.4203363, goal_y_m: 1650.699199}
planner: {seed: 32}
