# near-miss (case 62, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 604.2681665, y_m: 1944.59474, z_m: 297.9803843, heading_rad: -0.460721775, goal_x_m: 2395.731834, goal_y_m: 1055.40526}
  - {id: 1, x_m: 2141.037077, y_m: 694.3737653, z_m: 297.9803843, heading_rad: 2.242910027, goal_x_m: 895.7543519, goal_y_m: 2259.388441}
planner: {seed: 63}
