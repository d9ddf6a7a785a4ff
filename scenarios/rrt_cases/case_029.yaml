# near-thermal (case 29, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 1719.071521, y_m: 524.2911968, z_m: 566.6092334, heading_rad: 1.791659101, goal_x_m: 1280.928479, goal_y_m: 2475.708803}
  - {id: 1, x_m: 2442.382019, y_m: 1834.538684, z_m: 566.6092334, heading_rad: 3.48270832, goal_x_m: 557.6179814, goal_y_m: 1165.461316}
thermals:
  - {x_m: 1363.938097, y_m: 1537.790379, peak_mps: 3, radius_m: 80}
planner: {seed: 30}
