# crossing (case 91, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 608.6228534, y_m: 1953.262377, z_m: 470.4515368, heading_rad: -0.470421877, goal_x_m: 2391.377147, goal_y_m: 1046.737623}
  - {id: 1, x_m: 2243.691271, y_m: 831.4767819, z_m: 471.3440493, heading_rad: 2.409371389, goal_x_m: 756.3087288, goal_y_m: 2168.523218}
planner: {seed: 92}
