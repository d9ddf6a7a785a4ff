# crossing (case 43, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 590.9325229, y_m: 1083.35108, z_m: 446.4493018, heading_rad: 0.4297559089, goal_x_m: 2409.067477, goal_y_m: 1916.64892}
  - {id: 1, x_m: 921.0489309, y_m: 684.6377127, z_m: 444.0675888, heading_rad: 0.9533546845, goal_x_m: 2078.951069, goal_y_m: 2315.362287}
planner: {seed: 44}
