# converging (case 88, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 1194.59935, y_m: 2410.119274, z_m: 468.660967, heading_rad: 5.036143208, goal_x_m: 1805.40065, goal_y_m: 589.8807262}
  - {id: 1, x_m: 864.5139136, y_m: 780.4556415, z_m: 482.2012067, heading_rad: 7.130538311, goal_x_m: 2135.486086, goal_y_m: 2219.544359}
  - {id: 2, x_m: 2440.886737, y_m: 1309.425085, z_m: 470.6710873, heading_rad: 9.224933413, goal_x_m: 559.1132632, goal_y_m: 1690.574915}
planner: {seed: 89}
