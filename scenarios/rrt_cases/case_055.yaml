# crossing (case 55, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 698.565063, y_m: 901.9180309, z_m: 535.8142779, heading_rad: 0.6411057196, goal_x_m: 2301.434937, goal_y_m: 2098.081969}
  - {id: 1, x_m: 1104.97797, y_m: 581.3283527, z_m: 540.3890114, heading_rad: 1.164704495, goal_x_m: 1895.02203, goal_y_m: 2418.671647}
planner: {seed: 56}
