# low-altitude (case 147, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1257.966214, y_m: 1181.535486, z_m: 143.3311217, heading_rad: 0.9209243741, goal_x_m: 1618.743006, goal_y_m: 1656.24031}
  - {id: 1, x_m: 1731.116207, y_m: 1826.761899, z_m: 144.8590486, heading_rad: 4.062517028, goal_x_m: 1364.554967, goal_y_m: 1344.445984}
planner: {seed: 148}
