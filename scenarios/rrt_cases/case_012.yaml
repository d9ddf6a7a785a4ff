# head-on (case 12, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 1994.560737, y_m: 2369.143071, z_m: 428.8699896, heading_rad: -2.088125688, goal_x_m: 1005.439263, goal_y_m: 630.8569292}
  - {id: 1, x_m: 1003.622473, y_m: 631.8907209, z_m: 431.2952621, heading_rad: 1.053466966, goal_x_m: 1992.743947, goal_y_m: 2370.176863}
planner: {seed: 13}
