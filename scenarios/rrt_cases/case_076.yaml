# converging (case 76, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1828.446928, y_m: 2271.691811, z_m: 294.9203602, heading_rad: 4.309993898, goal_x_m: 1171.553072, goal_y_m: 728.3081891}
  - {id: 1, x_m: 667.4718238, y_m: 1398.597478, z_m: 310.355086, heading_rad: 6.404389, goal_x_m: 2332.528176, goal_y_m: 1601.402522}
  - {id: 2, x_m: 2004.081248, y_m: 829.710711, z_m: 305.0525408, heading_rad: 8.498784102, goal_x_m: 995.9187519, goal_y_m: 2170.289289}
planner: {seed: 77}
