# head-on (case 18, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 2439.078206, y_m: 1156.29646, z_m: 564.9648746, heading_rad: 2.790734785, goal_x_m: 560.9217942, goal_y_m: 1843.70354}
  - {id: 1, x_m: 563.7186734, y_m: 1851.345266, z_m: 563.2320797, heading_rad: 5.932327438, goal_x_m: 2441.875085, goal_y_m: 1163.938186}
planner: {seed: 19}
