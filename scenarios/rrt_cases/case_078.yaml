# head-on (case 78, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 1092.183553, y_m: 586.9360669, z_m: 278.9367512, heading_rad: 1.150735003, goal_x_m: 1907.816447, goal_y_m: 2413.063933}
  - {id: 1, x_m: 1905.76061, y_m: 2413.982164, z_m: 277.0100301, heading_rad: 4.292327656, goal_x_m: 1090.127717, goal_y_m: 587.8542982}
planner: {seed: 79}
