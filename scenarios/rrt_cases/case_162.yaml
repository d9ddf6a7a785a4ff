# low-altitude (case 162, made by soarsim make-rrt-cases)
class: low-altitude
uavs:
  - {id: 0, x_m: 1701.15975, y_m: 1845.737986, z_m: 122.0097725, heading_rad: -2.097746259, goal_x_m: 1468.397123, goal_y_m: 1445.683393}
  - {id: 1, x_m: 1288.140064, y_m: 1160.487673, z_m: 121.9658776, heading_rad: 1.043846394, goal_x_m: 1520.764576, goal_y_m: 1560.304885}
planner: {seed: 163}
