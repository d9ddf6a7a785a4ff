# shared-thermal (case 161, made by soarsim make-rrt-cases)
class: shared-thermal
uavs:
  - {id: 0, x_m: 1760.694271, y_m: 554.7881793, z_m: 369.088207, heading_rad: 1.839910908, goal_x_m: 1478.168221, goal_y_m: 1591.241396}
  - {id: 1, x_m: 2445.211821, y_m: 1760.694271, z_m: 372.6762475, heading_rad: 3.410707235, goal_x_m: 1447.44935, goal_y_m: 1484.104199}
  - {id: 2, x_m: 1239.305729, y_m: 2445.211821, z_m: 371.288592, heading_rad: 4.981503562, goal_x_m: 1518.179839, goal_y_m: 1422.24216}
  - {id: 3, x_m: 554.7881793, y_m: 1239.305729, z_m: 382.2403332, heading_rad: 6.552299888, goal_x_m: 1551.646858, goal_y_m: 1515.099411}
thermals:
  - {x_m: 1500, y_m: 1500, peak_mps: 3, radius_m: 80}
planner: {seed: 162}
