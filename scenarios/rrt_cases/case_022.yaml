# converging (case 22, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1749.244445, y_m: 2456.736941, z_m: 368.9148778, heading_rad: 4.457538474, goal_x_m: 1250.755555, goal_y_m: 543.2630592}
  - {id: 1, x_m: 543.2630592, y_m: 1749.244445, z_m: 373.698638, heading_rad: 6.028334801, goal_x_m: 2456.736941, goal_y_m: 1250.755555}
  - {id: 2, x_m: 1250.755555, y_m: 543.2630592, z_m: 373.2801286, heading_rad: 7.599131127, goal_x_m: 1749.244445, goal_y_m: 2456.736941}
  - {id: 3, x_m: 2456.736941, y_m: 1250.755555, z_m: 360.5385146, heading_rad: 9.169927454, goal_x_m: 543.2630592, goal_y_m: 1749.244445}
planner: {seed: 23}
