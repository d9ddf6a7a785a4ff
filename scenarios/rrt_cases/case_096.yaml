# head-on (case 96, made by soarsim make-rrt-cases)
class: head-on
uavs:
  - {id: 0, x_m: 817.281605, y_m: 769.3184051, z_m: 548.5886347, heading_rad: 0.8193197724, goal_x_m: 2182.718395, goal_y_m: 2230.681595}
  - {id: 1, x_m: 2184.53632, y_m: 2228.983002, z_m: 548.0865146, heading_rad: 3.960912426, goal_x_m: 819.0995298, goal_y_m: 767.619812}
planner: {seed: 97}
