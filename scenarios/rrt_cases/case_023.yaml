# near-thermal (case 23, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 2135.210275, y_m: 2272.339243, z_m: 371.3596251, heading_rad: -2.259077074, goal_x_m: 864.7897251, goal_y_m: 727.6607568}
  - {id: 1, x_m: 1170.032559, y_m: 2443.992314, z_m: 371.3596251, heading_rad: -1.234527243, goal_x_m: 1829.967441, goal_y_m: 556.0076864}
thermals:
  - {x_m: 1375.58939, y_m: 1549.930912, peak_mps: 3, radius_m: 80}
planner: {seed: 24}
