# near-miss (case 104, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2383.905193, y_m: 1967.666131, z_m: 547.4988782, heading_rad: -2.654944132, goal_x_m: 616.094807, goal_y_m: 1032.333869}
  - {id: 1, x_m: 2017.650939, y_m: 2394.717418, z_m: 547.4988782, heading_rad: -2.09530463, goal_x_m: 1016.076006, goal_y_m: 663.5768544}
planner: {seed: 105}
