# near-thermal (case 41, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2420.134737, y_m: 1108.398076, z_m: 451.2835642, heading_rad: 2.739220738, goal_x_m: 579.8652634, goal_y_m: 1891.601924}
  - {id: 1, x_m: 1148.283296, y_m: 2436.10649, z_m: 451.2835642, heading_rad: 5.07179333, goal_x_m: 1851.716704, goal_y_m: 563.8935102}
thermals:
  - {x_m: 1630.640083, y_m: 1395.426296, peak_mps: 3, radius_m: 80}
planner: {seed: 42}
