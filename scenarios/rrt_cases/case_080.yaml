# near-miss (case 80, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 1770.324144, y_m: 2462.769369, z_m: 422.5174713, heading_rad: -1.844526021, goal_x_m: 1229.675856, goal_y_m: 537.2306313}
  - {id: 1, x_m: 497.8298824, y_m: 1790.666023, z_m: 422.5174713, heading_rad: -0.2822911915, goal_x_m: 2418.669348, goal_y_m: 1233.552257}
planner: {seed: 81}
