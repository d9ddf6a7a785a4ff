# near-thermal (case 17, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 877.748263, y_m: 717.1827954, z_m: 582.0454852, heading_rad: 0.8991804474, goal_x_m: 2122.251737, goal_y_m: 2282.817205}
  - {id: 1, x_m: 2470.36215, y_m: 1258.344672, z_m: 582.0454852, heading_rad: 2.897521277, goal_x_m: 529.6378498, goal_y_m: 1741.655328}
thermals:
  - {x_m: 1332.352773, y_m: 1583.546002, peak_mps: 3, radius_m: 80}
planner: {seed: 18}
