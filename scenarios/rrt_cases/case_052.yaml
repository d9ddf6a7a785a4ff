# converging (case 52, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1511.669739, y_m: 2481.741679, z_m: 580.2239278, heading_rad: 4.700502769, goal_x_m: 1488.330261, goal_y_m: 518.2583212}
  - {id: 1, x_m: 569.9143267, y_m: 1814.473444, z_m: 568.6796284, heading_rad: 5.95713983, goal_x_m: 2430.085673, goal_y_m: 1185.526556}
  - {id: 2, x_m: 913.5057024, y_m: 712.6135983, z_m: 571.7532277, heading_rad: 7.213776891, goal_x_m: 2086.494298, goal_y_m: 2287.386402}
  - {id: 3, x_m: 2067.612263, y_m: 698.8949972, z_m: 585.1672655, heading_rad: 8.470413953, goal_x_m: 932.3877368, goal_y_m: 2301.105003}
  - {id: 4, x_m: 2437.297969, y_m: 1792.276281, z_m: 576.5799915, heading_rad: 9.727051014, goal_x_m: 562.7020313, goal_y_m: 1207.723719}
planner: {seed: 53}
