# near-miss (case 50, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 1824.985842, y_m: 554.2811187, z_m: 573.727747, heading_rad: 1.901793084, goal_x_m: 1175.014158, goal_y_m: 2445.718881}
  - {id: 1, x_m: 2341.631276, y_m: 2114.96519, z_m: 573.727747, heading_rad: 3.772615458, goal_x_m: 726.7822647, goal_y_m: 935.0233822}
planner: {seed: 51}
