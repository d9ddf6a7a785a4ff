# head-on (case 72, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2428.823921, y_m: 1129.478578, z_m: 320.4437399, heading_rad: 2.762022317, goal_x_m: 571.1760793, goal_y_m: 1870.521422}
  - {id: 1, x_m: 570.7901622, y_m: 1869.554004, z_m: 320.0064377, heading_rad: 5.90361497, goal_x_m: 2428.438004, goal_y_m: 1128.51116}
planner: {seed: 73}
