# converging (case 16, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 2139.905049, y_m: 2007.018426, z_m: 338.6495756, heading_rad: 3.811641597, goal_x_m: 860.0949508, goal_y_m: 992.9815741}
  - {id: 1, x_m: 740.9566384, y_m: 1800.664816, z_m: 351.6193749, heading_rad: 5.9060367, goal_x_m: 2259.043362, goal_y_m: 1199.335184}
  - {id: 2, x_m: 1619.138312, y_m: 692.3167585, z_m: 338.5500415, heading_rad: 8.000431802, goal_x_m: 1380.861688, goal_y_m: 2307.683242}
planner: {seed: 17}
