# head-on (case 60, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2303.920207, y_m: 2094.737169, z_m: 415.8013018, heading_rad: -2.504653981, goal_x_m: 696.0797926, goal_y_m: 905.2628311}
  - {id: 1, x_m: 692.2452829, y_m: 910.4460279, z_m: 413.8506517, heading_rad: 0.6369386724, goal_x_m: 2300.085698, goal_y_m: 2099.920366}
planner: {seed: 61}
