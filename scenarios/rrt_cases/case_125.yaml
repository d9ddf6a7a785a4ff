# converging-many (case 125, made by soarsim make-rrt-cases)
class: converging-many
uavs:
  - {id: 0, x_m: 2388.617577, y_m: 1824.669518, z_m: 528.2934052, heading_rad: 3.49188932, goal_x_m: 611.3824233, goal_y_m: 1175.330482}
  - {id: 1, x_m: 1663.136738, y_m: 2431.900155, z_m: 517.0419692, heading_rad: 4.539086871, goal_x_m: 1336.863262, goal_y_m: 568.0998451}
  - {id: 2, x_m: 774.5191609, y_m: 2107.230637, z_m: 521.2646394, heading_rad: 5.586284422, goal_x_m: 2225.480839, goal_y_m: 892.7693635}
  - {id: 3, x_m: 611.3824233, y_m: 1175.330482, z_m: 519.2317361, heading_rad: 6.633481973, goal_x_m: 2388.617577, goal_y_m: 1824.669518}
  - {id: 4, x_m: 1336.863262, y_m: 568.0998451, z_m: 522.5611335, heading_rad: 7.680679525, goal_x_m: 1663.136738, goal_y_m: 2431.900155}
  - {id: 5, x_m: 2225.480839, y_m: 892.7693635, z_m: 527.4708761, heading_rad: 8.727877076, goal_x_m: 774.5191609, goal_y_m: 2107.230637}
planner: {seed: 126}
