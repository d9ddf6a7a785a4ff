# crossing (case 61, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 631.0435869, y_m: 1005.111374, z_m: 428.9515474, heading_rad: 0.5177066572, goal_x_m: 2368.956413, goal_y_m: 1994.888626}
  - {id: 1, x_m: 788.7391603, y_m: 797.0718259, z_m: 425.6118554, heading_rad: 0.779506045, goal_x_m: 2211.26084, goal_y_m: 2202.928174}
planner: {seed: 62}
