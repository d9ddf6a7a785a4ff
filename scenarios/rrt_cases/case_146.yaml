# shared-thermal (case 146, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 809.1223906, y_m: 2032.530274, z_m: 366.8671195, heading_rad: 5.626502909, goal_x_m: 1549.840437, goal_y_m: 1451.376295}
  - {id: 1, x_m: 967.4697262, y_m: 809.1223906, z_m: 356.830312, heading_rad: 7.197299236, goal_x_m: 1526.187444, goal_y_m: 1544.111463}
  - {id: 2, x_m: 2190.877609, y_m: 967.4697262, z_m: 358.3843455, heading_rad: 8.768095563, goal_x_m: 1429.763349, goal_y_m: 1543.13081}
  - {id: 3, x_m: 2032.530274, y_m: 2190.877609, z_m: 359.3441566, heading_rad: 10.33889189, goal_x_m: 1460.76664, goal_y_m: 1433.56799}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 147}
