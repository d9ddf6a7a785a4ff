# head-on (case 36, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 574.2952559, y_m: 1878.246912, z_m: 369.6710232, heading_rad: -0.387901775, goal_x_m: 2425.704744, goal_y_m: 1121.753088}
  - {id: 1, x_m: 2424.203911, y_m: 1118.080016, z_m: 373.5098467, heading_rad: 2.753690879, goal_x_m: 572.7944231, goal_y_m: 1874.573841}
planner: {seed: 37}
