# low-altitude (case 127, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1874.835839, y_m: 1639.635575, z_m: 143.6353567, heading_rad: -2.784993952, goal_x_m: 1314.319883, goal_y_m: 1430.829587}
  - {id: 1, x_m: 1123.79074, y_m: 1364.051217, z_m: 146.6164826, heading_rad: 0.3565987017, goal_x_m: 1701.785222, goal_y_m: 1579.368386}
planner: {seed: 128}
