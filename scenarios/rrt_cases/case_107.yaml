# near-thermal (case 107, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2154.55664, y_m: 2256.012966, z_m: 304.5897235, heading_rad: -2.284392353, goal_x_m: 845.4433599, goal_y_m: 743.9870339}
  - {id: 1, x_m: 501.3052938, y_m: 1448.922766, z_m: 304.5897235, heading_rad: 0.05109946921, goal_x_m: 2498.694706, goal_y_m: 1551.077234}
thermals:
  - {x_m: 1737.688319, y_m: 1562.631019, peak_mps: 3, radius_m: 80}
planner: {seed: 108}
