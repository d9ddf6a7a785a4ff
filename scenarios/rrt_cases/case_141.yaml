# shared-thermal (case 141, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 1171.548236, y_m: 712.6012981, z_m: 503.1492033, heading_rad: 1.175605997, goal_x_m: 1526.842072, goal_y_m: 1581.579951}
  - {id: 1, x_m: 2346.133161, y_m: 1609.251779, z_m: 503.8718424, heading_rad: 3.270001099, goal_x_m: 1403.677161, goal_y_m: 1488.72576}
  - {id: 2, x_m: 982.3186034, y_m: 2178.146923, z_m: 490.5378867, heading_rad: 5.364396201, goal_x_m: 1552.0721, goal_y_m: 1445.197982}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 142}
