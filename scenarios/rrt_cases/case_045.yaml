# altitude-offset (case 45, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 524.0368252, y_m: 1717.935498, z_m: 356.6268352, heading_rad: -0.219698621, goal_x_m: 2475.963175, goal_y_m: 1282.064502}
  - {id: 1, x_m: 1837.593608, y_m: 558.7080388, z_m: 374.0407466, heading_rad: 1.91515557, goal_x_m: 1162.406392, goal_y_m: 2441.291961}
planner: {seed: 46}
