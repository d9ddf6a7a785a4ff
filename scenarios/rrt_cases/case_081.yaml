# altitude-offset (case 81, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 660.1503829, y_m: 2042.819142, z_m: 508.7592297, heading_rad: -0.5737902044, goal_x_m: 2339.849617, goal_y_m: 957.1808582}
  - {id: 1, x_m: 1870.137986, y_m: 571.0232129, z_m: 518.2895897, heading_rad: 1.949953879, goal_x_m: 1129.862014, goal_y_m: 2428.976787}
planner: {seed: 82}
