# altitude-offset (case 117, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 1664.428166, y_m: 513.6109397, z_m: 537.8579456, heading_rad: 1.735974585, goal_x_m: 1335.571834, goal_y_m: 2486.38906}
  - {id: 1, x_m: 2162.915935, y_m: 2248.693838, z_m: 552.3936732, heading_rad: 3.987682206, goal_x_m: 837.0840652, goal_y_m: 751.3061617}
planner: {seed: 118}
