# near-miss (case 2, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2085.933694, y_m: 689.6410013, z_m: 256.6988631, heading_rad: 2.196828103, goal_x_m: 914.0663064, goal_y_m: 2310.358999}
  - {id: 1, x_m: 2481.42567, y_m: 1837.62083, z_m: 256.6988631, heading_rad: 3.472921769, goal_x_m: 590.2040353, goal_y_m: 1187.020548}
planner: {seed: 3}
