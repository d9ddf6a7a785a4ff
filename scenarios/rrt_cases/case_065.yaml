# near-thermal (case 65, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 1388.347753, y_m: 2493.74734, z_m: 496.5644827, heading_rad: -1.458910788, goal_x_m: 1611.652247, goal_y_m: 506.25266}
  - {id: 1, x_m: 501.2509454, y_m: 1449.996741, z_m: 496.5644827, heading_rad: 0.05002412027, goal_x_m: 2498.749055, goal_y_m: 1550.003259}
thermals:
  - {x_m: 1303.119785, y_m: 1571.649846, peak_mps: 3, radius_m: 80}
planner: {seed: 66}
