# crossing (case 25, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 1208.93556, y_m: 543.2965498, z_m: 328.4721666, heading_rad: 1.275457065, goal_x_m: 1791.06444, goal_y_m: 2456.70345}
  - {id: 1, x_m: 2456.70345, y_m: 1208.93556, z_m: 329.6595987, heading_rad: 2.846253391, goal_x_m: 543.2965498, goal_y_m: 1791.06444}
planner: {seed: 26}
