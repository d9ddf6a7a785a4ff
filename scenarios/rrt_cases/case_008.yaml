# near-miss (case 8, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2038.974463, y_m: 2342.322105, z_m: 557.544315, heading_rad: -2.14001545, goal_x_m: 961.0255368, goal_y_m: 657.6778953}
  - {id: 1, x_m: 1369.375703, y_m: 2517.000682, z_m: 557.544315, heading_rad: -1.443054996, goal_x_m: 1624.16411, goal_y_m: 533.2963524}
planner: {seed: 9}
