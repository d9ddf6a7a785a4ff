# area-edge (case 163, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 500, y_m: 1500, z_m: 593.5533676, heading_rad: 0, goal_x_m: 2500, goal_y_m: 1500}
  - {id: 1, x_m: 576.298093, y_m: 1116.888023, z_m: 585.9279842, heading_rad: 0.3931629799, goal_x_m: 1739.277055, goal_y_m: 1599.241871}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 3000, y_max_m: 1619.241871}
planner: {seed: 164}
