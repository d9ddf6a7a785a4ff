# head-on (case 84, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2302.996951, y_m: 2095.983135, z_m: 522.3876222, heading_rad: -2.503103229, goal_x_m: 697.0030491, goal_y_m: 904.0168653}
  - {id: 1, x_m: 704.742918, y_m: 893.588565, z_m: 525.7511578, heading_rad: 0.638489425, goal_x_m: 2310.73682, goal_y_m: 2085.554834}
planner: {seed: 85}
