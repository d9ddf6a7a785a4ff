# altitude-offset (case 9, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 551.3960857, y_m: 1183.534182, z_m: 560.8549406, heading_rad: 0.3220014935, goal_x_m: 2448.603914, goal_y_m: 1816.465818}
  - {id: 1, x_m: 2264.936635, y_m: 855.8944619, z_m: 577.9906014, heading_rad: 2.441739275, goal_x_m: 735.0633649, goal_y_m: 2144.105538}
planner: {seed: 10}
