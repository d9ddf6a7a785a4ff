# converging (case 112, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 714.4238082, y_m: 1860.847188, z_m: 379.4810828, heading_rad: 5.852590785, goal_x_m: 2285.576192, goal_y_m: 1139.152812}
  - {id: 1, x_m: 1580.285264, y_m: 639.2474672, z_m: 378.6265464, heading_rad: 7.946985888, goal_x_m: 1419.714736, goal_y_m: 2360.752533}
  - {id: 2, x_m: 2205.290928, y_m: 1999.905345, z_m: 397.5333636, heading_rad: 10.04138099, goal_x_m: 794.7090722, goal_y_m: 1000.094655}
planner: {seed: 113}
