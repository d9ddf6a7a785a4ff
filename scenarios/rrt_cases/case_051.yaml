# altitude-offset (case 51, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1074.672493, y_m: 2405.039508, z_m: 436.7541819, heading_rad: -1.131472602, goal_x_m: 1925.327507, goal_y_m: 594.9604915}
  - {id: 1, x_m: 814.9240465, y_m: 771.5283548, z_m: 451.8934804, heading_rad: 0.8160883688, goal_x_m: 2185.075954, goal_y_m: 2228.471645}
planner: {seed: 52}
