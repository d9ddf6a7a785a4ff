# low-altitude (case 167, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1865.533695, y_m: 1662.434965, z_m: 150.8172185, heading_rad: -2.723424192, goal_x_m: 1277.865098, goal_y_m: 1401.288238}
  - {id: 1, x_m: 1132.794479, y_m: 1341.32721, z_m: 151.9658776, heading_rad: 0.4181684618, goal_x_m: 1727.030604, goal_y_m: 1605.3924}
planner: {seed: 168}
