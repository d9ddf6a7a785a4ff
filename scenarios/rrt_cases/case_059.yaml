# near-thermal (case 59, made by soarsim make-rrt-cases)
class: near-thermal
uavs:
  - {id: 0, x_m: 1454.666876, y_m: 2498.971925, z_m: 446.3862488, heading_rad: -1.525447661, goal_x_m: 1545.333124, goal_y_m: 501.0280745}
  - {id: 1, x_m: 500.5692403, y_m: 1533.736577, z_m: 446.3862488, heading_rad: -0.03374298029, goal_x_m: 2499.43076, goal_y_m: 1466.263423}
thermals:
  - {x_m: 1364.150512, y_m: 1423.504432, peak_mps: 3, radius_m: 80}
planner: {seed: 60}
