# altitude-offset (case 27, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1903.443134, y_m: 584.9952799, z_m: 466.5741092, heading_rad: 1.986073034, goal_x_m: 1096.556866, goal_y_m: 2415.00472}
  - {id: 1, x_m: 1899.816573, y_m: 2416.595171, z_m: 479.275998, heading_rad: 4.301072261, goal_x_m: 1100.183427, goal_y_m: 583.4048286}
planner: {seed: 28}
