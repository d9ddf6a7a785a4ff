# altitude-offset (case 105, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1855.208135, y_m: 565.2127619, z_m: 333.7391822, heading_rad: 1.93393304, goal_x_m: 1144.791865, goal_y_m: 2434.787238}
  - {id: 1, x_m: 2213.983814, y_m: 2200.162205, z_m: 343.5279486, heading_rad: 3.917217308, goal_x_m: 786.0161859, goal_y_m: 799.8377951}
planner: {seed: 106}
