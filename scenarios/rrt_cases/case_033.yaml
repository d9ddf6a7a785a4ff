# altitude-offset (case 33, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 2351.725599, y_m: 976.0119245, z_m: 505.6150765, heading_rad: 2.590066063, goal_x_m: 648.2744006, goal_y_m: 2023.988076}
  - {id: 1, x_m: 2163.000361, y_m: 2248.619076, z_m: 516.9642337, heading_rad: 3.987569435, goal_x_m: 836.9996385, goal_y_m: 751.3809242}
planner: {seed: 34}
