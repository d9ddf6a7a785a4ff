# area-edge (case 168, made by soarsim make-rrt-cases)
class: area-edge
uavs:
  - {id: 0, x_m: 500, y_m: 1500, z_m: 480.2538699, heading_rad: 6.283185307, goal_x_m: 2500, goal_y_m: 1500}
  - {id: 1, x_m: 1790.897853, y_m: 2456.754116, z_m: 481.0731393, heading_rad: -1.865961468, goal_x_m: 1470.025027, goal_y_m: 1401.413233}
area: {x_min_m: 0, y_min_m: 1381.413233, x_max_m: 3000, y_max_m: 3000}
planner: {seed: 169}
