# near-thermal (case 47, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2087.73766, y_m: 2309.05157, z_m: 475.1349311, heading_rad: -2.199056032, goal_x_m: 912.2623398, goal_y_m: 690.94843}
  - {id: 1, x_m: 681.7324059, y_m: 2074.837494, z_m: 475.1349311, heading_rad: -0.6124055365, goal_x_m: 2318.267594, goal_y_m: 925.1625061}
thermals:
  - {x_m: 1621.245244, y_m: 1609.091683, peak_mps: 3, radius_m: 80}
planner: {seed: 48}
