# near-miss (case 92, made by soarsim make-rrt-cases)
class: near-miss
uavs:
  - {id: 0, x_m: 2333.293635, y_m: 947.1693594, z_m: 586.1559272, heading_rad: 2.555835298, goal_x_m: 666.7063646, goal_y_m: 2052.830641}
  - {id: 1, x_m: 2040.826858, y_m: 2371.200007, z_m: 586.1559272, heading_rad: 4.15682728, goal_x_m: 985.9856453, goal_y_m: 671.9913631}
planner: {seed: 93}
