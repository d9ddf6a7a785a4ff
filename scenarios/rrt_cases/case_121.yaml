# shared-thermal (case 121, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 1831.997357, y_m: 672.6199748, z_m: 272.3402239, heading_rad: 1.952391404, goal_x_m: 1481.859528, goal_y_m: 1551.111896}
  - {id: 1, x_m: 2050.533442, y_m: 2201.208158, z_m: 277.5347035, heading_rad: 4.046786506, goal_x_m: 1449.535229, goal_y_m: 1436.822928}
  - {id: 2, x_m: 617.4692011, y_m: 1626.171867, z_m: 264.8992948, heading_rad: 6.141181608, goal_x_m: 1591.905134, goal_y_m: 1480.170967}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 122}
