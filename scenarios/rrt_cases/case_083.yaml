# near-thermal (case 83, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2441.064827, y_m: 1161.773758, z_m: 358.3683194, heading_rad: 2.796561238, goal_x_m: 558.9351726, goal_y_m: 1838.226242}
  - {id: 1, x_m: 2290.736254, y_m: 2112.156987, z_m: 358.3683194, heading_rad: 3.800378195, goal_x_m: 709.2637461, goal_y_m: 887.843013}
thermals:
  - {x_m: 1593.210801, y_m: 1640.139548, peak_mps: 3, radius_m: 80}
planner: {seed: 84}
