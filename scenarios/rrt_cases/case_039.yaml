# altitude-offset (case 39, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 2075.13102, y_m: 681.9386882, z_m: 451.0068476, heading_rad: 2.183560625, goal_x_m: 924.8689801, goal_y_m: 2318.061312}
  - {id: 1, x_m: 2149.408862, y_m: 2260.439432, z_m: 467.1302703, heading_rad: 4.005582165, goal_x_m: 850.5911376, goal_y_m: 739.5605682}
planner: {seed: 40}
