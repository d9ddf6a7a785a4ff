# converging (case 10, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 843.2089904, y_m: 2052.853816, z_m: 554.1950391, heading_rad: 5.583500349, goal_x_m: 2156.79101, goal_y_m: 947.1461844}
  - {id: 1, x_m: 947.1461844, y_m: 843.2089904, z_m: 547.4241506, heading_rad: 7.154296676, goal_x_m: 2052.853816, goal_y_m: 2156.79101}
  - {id: 2, x_m: 2156.79101, y_m: 947.1461844, z_m: 539.0616875, heading_rad: 8.725093003, goal_x_m: 843.2089904, goal_y_m: 2052.853816}
  - {id: 3, x_m: 2052.853816, y_m: 2156.79101, z_m: 540.1574138, heading_rad: 10.29588933, goal_x_m: 947.1461844, goal_y_m: 843.2089904}
planner: {seed: 11}
