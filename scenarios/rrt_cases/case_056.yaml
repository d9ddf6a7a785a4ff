# near-miss (case 56, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 503.9233473, y_m: 1411.505356, z_m: 579.0472792, heading_rad: 0.08861055722, goal_x_m: 2496.076653, goal_y_m: 1588.494644}
  - {id: 1, x_m: 1228.267212, y_m: 493.6879686, z_m: 579.0472792, heading_rad: 1.307058059, goal_x_m: 1749.649955, goal_y_m: 2424.532353}
planner: {seed: 57}
