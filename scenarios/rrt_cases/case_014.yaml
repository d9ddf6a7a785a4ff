# near-miss (case 14, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 1145.879265, y_m: 2435.199714, z_m: 563.6335515, heading_rad: -1.208822617, goal_x_m: 1854.120735, goal_y_m: 564.800286}
  - {id: 1, x_m: 838.6562284, y_m: 722.1839642, z_m: 563.6335515, heading_rad: 0.8661528988, goal_x_m: 2134.180666, goal_y_m: 2245.869112}
planner: {seed: 15}
