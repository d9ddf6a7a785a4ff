# near-miss (case 116, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2252.843153, y_m: 841.8000408, z_m: 543.5141406, heading_rad: 2.42316739, goal_x_m: 747.1568465, goal_y_m: 2158.199959}
  - {id: 1, x_m: 1948.854503, y_m: 2426.352257, z_m: 543.5141406, heading_rad: 4.261185881, goal_x_m: 1076.757409, goal_y_m: 626.5059692}
planner: {seed: 117}
