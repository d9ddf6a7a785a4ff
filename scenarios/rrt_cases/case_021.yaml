# altitude-offset (case 21, made by soarsim make-rrt-cases)
class: altitude-offset
uavs:
  - {id: 0, x_m: 702.9226647, y_m: 896.1227595, z_m: 463.1171295, heading_rad: 0.6483565191, goal_x_m: 2297.077335, goal_y_m: 2103.877241}
  - {id: 1, x_m: 2427.557491, y_m: 1126.31952, z_m: 475.5438418, heading_rad: 2.758618862, goal_x_m: 572.4425091, goal_y_m: 1873.68048}
planner: {seed: 22}
