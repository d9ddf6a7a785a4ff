# converging (case 94, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1722.953324, y_m: 2389.350726, z_m: 257.809128, heading_rad: 4.466758906, goal_x_m: 1277.046676, goal_y_m: 610.6492737}
  - {id: 1, x_m: 723.0735624, y_m: 1986.8657, z_m: 256.1259424, heading_rad: 5.723395967, goal_x_m: 2276.926438, goal_y_m: 1013.1343}
  - {id: 2, x_m: 796.8797312, y_m: 911.548824, z_m: 260.2114158, heading_rad: 6.980033029, goal_x_m: 2203.120269, goal_y_m: 2088.451176}
  - {id: 3, x_m: 1842.374213, y_m: 649.4514729, z_m: 247.2599026, heading_rad: 8.23667009, goal_x_m: 1157.625787, goal_y_m: 2350.548527}
  - {id: 4, x_m: 2414.719169, y_m: 1562.783277, z_m: 247.7290435, heading_rad: 9.493307151, goal_x_m: 585.2808305, goal_y_m: 1437.216723}
planner: {seed: 95}
