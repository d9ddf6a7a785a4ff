# near-thermal (case 89, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 533.2220252, y_m: 1755.61758, z_m: 258.7557512, heading_rad: -0.2584864519, goal_x_m: 2466.777975, goal_y_m: 1244.38242}
  - {id: 1, x_m: 874.3856513, y_m: 719.8675198, z_m: 258.7557512, heading_rad: 0.8948775495, goal_x_m: 2125.614349, goal_y_m: 2280.13248}
thermals:
  - {x_m: 1466.610817, y_m: 1643.627404, peak_mps: 3, radius_m: 80}
planner: {seed: 90}
