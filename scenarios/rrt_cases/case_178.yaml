# area-edge (case 178, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 1500, y_m: 500, z_m: 263.4244798, heading_rad: 1.570796327, goal_x_m: 1500, goal_y_m: 2500}
  - {id: 1, x_m: 740.4879419, y_m: 849.5067767, z_m: 264.1435768, heading_rad: 0.7082336512, goal_x_m: 1627.433226, goal_y_m: 1609.141717}
area: {x_min_m: 0, y_min_m: 0, x_max_m: 1647.433226, y_max_m: 3000}
planner: {seed: 179}
