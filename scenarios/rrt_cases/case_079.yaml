# crossing (case 79, made by soarsim make-rrt-cases)
class: crossing
uavs:
  - {id: 0, x_m: 2405.54104, y_m: 1924.258677, z_m: 591.0098806, heading_rad: -2.703449577, goal_x_m: 594.4589601, goal_y_m: 1075.741323}
  - {id: 1, x_m: 515.5082971, y_m: 1324.568854, z_m: 596.6597153, heading_rad: 0.1763436887, goal_x_m: 2484.491703, goal_y_m: 1675.431146}
planner: {seed: 80}
