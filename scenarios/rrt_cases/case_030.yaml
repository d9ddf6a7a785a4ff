# head-on (case 30, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 1505.208164, y_m: 500.0135626, z_m: 555.4331671, heading_rad: 1.576004514, goal_x_m: 1494.791836, goal_y_m: 2499.986437}
  - {id: 1, x_m: 1482.158058, y_m: 2499.920638, z_m: 558.8054209, heading_rad: 4.717597168, goal_x_m: 1492.574386, goal_y_m: 499.9477629}
planner: {seed: 31}
