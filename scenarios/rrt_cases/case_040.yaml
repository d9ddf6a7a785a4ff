# converging (case 40, made by soarsim make-rrt-cases)
class: converging
uavs:
  - {id: 0, x_m: 710.6105383, y_m: 1068.386865, z_m: 311.5279439, heading_rad: 0.5003586748, goal_x_m: 2289.389462, goal_y_m: 1931.613135}
  - {id: 1, x_m: 1666.553726, y_m: 615.8702149, z_m: 320.0908261, heading_rad: 1.756995736, goal_x_m: 1333.446274, goal_y_m: 2384.129785}
  - {id: 2, x_m: 2392.325325, y_m: 1385.190877, z_m: 302.2931866, heading_rad: 3.013632798, goal_x_m: 607.674675, goal_y_m: 1614.809123}
  - {id: 3, x_m: 1884.933654, y_m: 2313.173845, z_m: 321.9287492, heading_rad: 4.270269859, goal_x_m: 1115.066346, goal_y_m: 686.826155}
  - {id: 4, x_m: 845.5767567, y_m: 2117.378198, z_m: 315.6756091, heading_rad: 5.526906921, goal_x_m: 2154.423243, goal_y_m: 882.6218023}
planner: {seed: 41}
