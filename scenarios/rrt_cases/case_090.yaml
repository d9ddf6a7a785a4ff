# head-on (case 90, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2201.404328, y_m: 787.2363866, z_m: 454.6045717, heading_rad: 2.348162176, goal_x_m: 798.5956719, goal_y_m: 2212.763613}
  - {id: 1, x_m: 794.7799006, y_m: 2209.008654, z_m: 452.043754, heading_rad: 5.48975483, goal_x_m: 2197.588557, goal_y_m: 783.4814271}
planner: {seed: 91}
