# head-on (case 114, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 1930.03623, y_m: 2402.811631, z_m: 546.0376225, heading_rad: -2.015329233, goal_x_m: 1069.96377, goal_y_m: 597.188369}
  - {id: 1, x_m: 1071.239039, y_m: 596.5809203, z_m: 550.4978733, heading_rad: 1.12626342, goal_x_m: 1931.311498, goal_y_m: 2402.204182}
planner: {seed: 115}
