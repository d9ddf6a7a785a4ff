# head-on (case 48, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2023.827331, y_m: 648.1755302, z_m: 514.8264862, heading_rad: 2.1221342, goal_x_m: 976.1726691, goal_y_m: 2351.82447}
  - {id: 1, x_m: 964.9942323, y_m: 2344.950318, z_m: 510.9147843, heading_rad: 5.263726854, goal_x_m: 2012.648894, goal_y_m: 641.3013784}
planner: {seed: 49}
