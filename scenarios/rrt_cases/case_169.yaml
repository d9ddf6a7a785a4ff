# committed-traffic (case 169, made by soarsim make-rrt-cases)
class: committed-traffic
uavs:
  - {id: 0, x_m: 2152.198571, y_m: 2258.048168, z_m: 589.4202344, heading_rad: -2.281277463, goal_x_m: 847.8014295, goal_y_m: 741.9518323}
  - {id: 1, x_m: 936.5831085, y_m: 2326.172746, z_m: 596.8559985, heading_rad: -0.9722805235, goal_x_m: 2063.416892, goal_y_m: 673.8272539}
traffic:
  - {id: 100, x_m: 709.83565, y_m: 1315.355751, z_m: 592.5127047, heading_rad: 0.2449454643, goal_x_m: 2507.131539, goal_y_m: 1764.616327}
  - {id: 101, x_m: 2430.652727, y_m: 1469.148804, z_m: 589.854472, heading_rad: 3.101728505, goal_x_m: 411.9612562, goal_y_m: 1549.664875}
  - {id: 102, x_m: 2386.622309, y_m: 1662.307958, z_m: 598.4763156, heading_rad: -2.993966862, goal_x_m: 482.0635271, goal_y_m: 1379.085507}
planner: {seed: 170}
